// Uniform bicubic B-splines. Basis: B0 = (1-t)^3/6, B1 = (3t^3 - 6t^2 + 4)/6,
// B2 = (-3t^3 + 3t^2 + 3t + 1)/6, B3 = t^3/6 (the uniform cubic B-spline).
#include "surface/bspline.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace orchid {

std::array<double, 4> bspline_basis(double t) {
  const double s = 1 - t, t2 = t * t, t3 = t2 * t;
  return {s * s * s / 6, (3 * t3 - 6 * t2 + 4) / 6, (-3 * t3 + 3 * t2 + 3 * t + 1) / 6, t3 / 6};
}

std::array<double, 4> bspline_basis_derivative(double t) {
  const double s = 1 - t, t2 = t * t;
  return {-s * s / 2, (9 * t2 - 12 * t) / 6, (-9 * t2 + 6 * t + 3) / 6, t2 / 2};
}

BSplineSurface::BSplineSurface(std::size_t rows, std::size_t columns, std::vector<Vec3> points)
    : rows_(rows), columns_(columns), points_(std::move(points)) {
  if (rows < 4 || columns < 4 || points_.size() != rows * columns)
    throw std::invalid_argument("a bicubic B-spline needs a net of at least 4 x 4 points");
  Vec3 lo = points_[0], hi = points_[0];
  for (const Vec3& p : points_) {
    lo = {std::min(lo.x, p.x), std::min(lo.y, p.y), std::min(lo.z, p.z)};
    hi = {std::max(hi.x, p.x), std::max(hi.y, p.y), std::max(hi.z, p.z)};
  }
  size_ = length(hi - lo);
}

std::pair<std::size_t, double> BSplineSurface::locate(double s, std::size_t count) {
  const std::size_t patches = count - 3;
  const double x = std::clamp(s, 0.0, 1.0) * static_cast<double>(patches);
  const std::size_t i = std::min(static_cast<std::size_t>(x), patches - 1);
  return {i, x - static_cast<double>(i)};
}

Vec3 BSplineSurface::point(double u, double v) const {
  const auto [c, tu] = locate(u, columns_);
  const auto [r, tv] = locate(v, rows_);
  const auto bu = bspline_basis(tu), bv = bspline_basis(tv);
  Vec3 p{0, 0, 0};
  for (int j = 0; j < 4; ++j)
    for (int i = 0; i < 4; ++i) p = p + at(r + j, c + i) * (bv[j] * bu[i]);
  return p;
}

std::pair<Vec3, Vec3> BSplineSurface::derivatives(double u, double v) const {
  const auto [c, tu] = locate(u, columns_);
  const auto [r, tv] = locate(v, rows_);
  const auto bu = bspline_basis(tu), bv = bspline_basis(tv);
  const auto du = bspline_basis_derivative(tu), dv = bspline_basis_derivative(tv);
  Vec3 su{0, 0, 0}, sv{0, 0, 0};
  for (int j = 0; j < 4; ++j)
    for (int i = 0; i < 4; ++i) {
      su = su + at(r + j, c + i) * (bv[j] * du[i]);
      sv = sv + at(r + j, c + i) * (dv[j] * bu[i]);
    }
  // d/du of the global parameter: each patch spans 1 / patches of it.
  return {su * static_cast<double>(columns_ - 3), sv * static_cast<double>(rows_ - 3)};
}

Vec3 BSplineSurface::normal(double u, double v) const {
  auto [su, sv] = derivatives(u, v);
  Vec3 n = cross(su, sv);
  const double a = length(su), b = length(sv);
  // A collapsed edge (a tip where a row shrinks to a point) leaves one derivative as
  // rounding noise, whose cross product points anywhere: look a little inside instead.
  const double tiny = 1e-9 * size_;
  if (!(a > tiny) || !(b > tiny) || !(length(n) > 1e-9 * a * b)) {
    const double eps = 1e-3;
    auto [su2, sv2] = derivatives(std::clamp(u, eps, 1 - eps), std::clamp(v, eps, 1 - eps));
    n = cross(su2, sv2);
  }
  return normalized(n);
}

Mesh3 BSplineSurface::tessellate(std::size_t nu, std::size_t nv) const {
  nu = std::max<std::size_t>(nu, 1), nv = std::max<std::size_t>(nv, 1);
  Mesh3 m;
  for (std::size_t j = 0; j <= nv; ++j)
    for (std::size_t i = 0; i <= nu; ++i) {
      const double u = static_cast<double>(i) / nu, v = static_cast<double>(j) / nv;
      m.positions.push_back(point(u, v));
      m.normals.push_back(normal(u, v));
      m.uvs.push_back({u, v});
    }
  const auto w = static_cast<std::uint32_t>(nu + 1);
  // Where a row or column of the net collapses to a point (a petal's tip) its triangles
  // have no area; importers split such degenerate primitives off, so they are dropped.
  const double tiny = 1e-12 * size_ * size_;
  auto add = [&](Triangle t) {
    if (length(cross(m.positions[t[1]] - m.positions[t[0]], m.positions[t[2]] - m.positions[t[0]])) > tiny)
      m.triangles.push_back(t);
  };
  for (std::uint32_t j = 0; j < nv; ++j)
    for (std::uint32_t i = 0; i < nu; ++i) {
      const std::uint32_t a = j * w + i, b = a + 1, c = a + w, d = c + 1;
      // (u right, v along) with normal u x v: counter-clockwise a, b, d then a, d, c.
      add({a, b, d});
      add({a, d, c});
    }
  return m;
}

BSplineSurface BSplineSurface::clamped() const {
  const std::size_t rows = rows_ + 4, columns = columns_ + 4;
  std::vector<Vec3> p(rows * columns);
  for (std::size_t r = 0; r < rows; ++r)
    for (std::size_t c = 0; c < columns; ++c)
      p[r * columns + c] = at(std::clamp<std::size_t>(r, 2, rows_ + 1) - 2, std::clamp<std::size_t>(c, 2, columns_ + 1) - 2);
  return BSplineSurface(rows, columns, std::move(p));
}

BSplineSurface BSplineSurface::natural() const {
  const std::size_t rows = rows_ + 2, columns = columns_ + 2;
  // Index i of the extended net along a side of n points, as the point and the one it
  // is reflected through (the same point inside the net).
  auto source = [](std::size_t i, std::size_t n) -> std::pair<std::size_t, std::size_t> {
    if (i == 0) return {0, 1};
    if (i == n + 1) return {n - 1, n - 2};
    return {i - 1, i - 1};
  };
  std::vector<Vec3> p(rows * columns);
  for (std::size_t r = 0; r < rows; ++r)
    for (std::size_t c = 0; c < columns; ++c) {
      const auto [r0, r1] = source(r, rows_);
      const auto [c0, c1] = source(c, columns_);
      // Reflected across each side it lies beyond: 2 P0 - P1 in rows, then in columns.
      const Vec3 row_edge = at(r0, c0) * 2.0 - at(r1, c0), row_next = at(r0, c1) * 2.0 - at(r1, c1);
      p[r * columns + c] = c0 == c1 ? row_edge : row_edge * 2.0 - row_next;
    }
  return BSplineSurface(rows, columns, std::move(p));
}

}  // namespace orchid

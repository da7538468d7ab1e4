// Three-stroke petals and sepals (orchid paper section 3.3). Readings of the paper: the
// strokes are parameterised by arc length and matched at equal fractions, and their
// curves' control points solved from them (surface/petal_rows.h) so that the surface's
// edges and middle are the strokes drawn; modifiers displace control points toward the
// viewer (+z), as Fig. 2 (C) pulls them "upwards".
#include "surface/petal.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "base/budget.h"
#include "geometry/polyline.h"
#include "geometry/ring_order.h"

namespace orchid {
namespace {

// A curve of [x, dz] points read as a function of x (sorted, clamped at its ends).
double curve_at(std::vector<Vec2> curve, double x) {
  std::sort(curve.begin(), curve.end(), [](Vec2 a, Vec2 b) { return a.x < b.x; });
  if (x <= curve.front().x) return curve.front().y;
  for (std::size_t i = 0; i + 1 < curve.size(); ++i)
    if (x <= curve[i + 1].x) {
      const double w = curve[i + 1].x - curve[i].x;
      return w > 0 ? curve[i].y + (curve[i + 1].y - curve[i].y) * (x - curve[i].x) / w : curve[i].y;
    }
  return curve.back().y;
}

// The control points across one row, from its left edge's (column 0) to its right
// edge's, such that the uniform B-spline across passes through the axis's at the
// middle knot: (C[m-1] + 4 C[m] + C[m+1]) / 6 = axis. C[m -+ 1] lie either side of the
// axis along the direction bisecting the two edges' (as far as a third of the nearer
// edge's distance on a side twice as far, so that the polygon across never doubles
// back), and the middle point is moved to balance them; the rest run evenly to the edges.
// A row whose edges are both on the axis (the base, the tip) is that one point.
std::vector<Vec2> row_across(Vec2 l, Vec2 a, Vec2 r, std::size_t columns) {
  const std::size_t m = columns / 2;
  const auto h = static_cast<double>(m);
  const Vec2 to_left = l - a, to_right = r - a;
  const double left_far = length(to_left), right_far = length(to_right);
  auto unit = [](Vec2 v) { return length(v) > 0 ? v * (1 / length(v)) : Vec2{0, 0}; };
  Vec2 across = unit(unit(to_left) - unit(to_right));
  if (length(across) == 0) across = unit(to_left);  // the edges on one side: wrongly drawn, refused by the caller
  const double dl = std::min(left_far, 2 * right_far) / h, dr = std::min(right_far, 2 * left_far) / h;
  const Vec2 near_left = a + across * dl, near_right = a - across * dr;
  std::vector<Vec2> row(columns);
  row[m] = a - across * ((dl - dr) / 4);
  for (std::size_t j = 1; j <= m; ++j) {
    const double f = static_cast<double>(j - 1) / (h - 1);
    row[m - j] = lerp(near_left, l, f);
    row[m + j] = lerp(near_right, r, f);
  }
  return row;
}

// The modifiers' displacement at fraction t along the axis and k across (-1 to 1).
double lift(const std::vector<Modifier>& modifiers, double t, double k) {
  double z = 0;
  for (const Modifier& m : modifiers) {
    if (m.curve.size() < 2) continue;
    if (m.kind == Modifier::Kind::Along) {
      z += curve_at(m.curve, t);
    } else {
      const double fade = t <= m.at ? t / m.at : (1 - t) / (1 - m.at);
      z += fade * curve_at(m.curve, k);
    }
  }
  return z;
}

// The net of the fitted rows, flat (`modifiers` null) or lifted by the modifiers.
BSplineSurface petal_net(const PetalRows& fit, std::size_t columns, const std::vector<Modifier>* modifiers) {
  const std::size_t rows = fit.axis.size();
  const auto half = static_cast<double>(columns / 2);
  std::vector<Vec3> net;
  for (std::size_t r = 0; r < rows; ++r) {
    const double t = static_cast<double>(r) / static_cast<double>(rows - 1);
    const std::vector<Vec2> row = row_across(fit.left[r], fit.axis[r], fit.right[r], columns);
    for (std::size_t c = 0; c < columns; ++c) {
      const double k = (static_cast<double>(c) - half) / half;  // -1 left edge .. 1 right edge
      net.push_back({row[c].x, row[c].y, modifiers ? lift(*modifiers, t, k) : 0});
    }
  }
  return BSplineSurface(rows, columns, std::move(net)).natural();
}

// Whether a flat mesh has triangles turning both ways: a sheet that turns over.
bool turns_over(const Mesh3& flat) {
  bool positive = false, negative = false;
  for (const Triangle& t : flat.triangles) {
    const Vec3& a = flat.positions[t[0]];
    const double z = cross(flat.positions[t[1]] - a, flat.positions[t[2]] - a).z;
    positive = positive || z > 0;
    negative = negative || z < 0;
  }
  return positive && negative;
}

// The strokes' fitted rows and the flat mesh they make. Where an edge runs across its
// rows nearly as fast as along them (the teeth of a shallow zigzag), the mesh following
// every tooth can turn over: then the fit is made again with two thirds the spans, down
// to 8, smoother and nearer one sheet (if it still turns over, the part is refused).
PetalRows sheet_rows(const std::vector<Vec2>& axis, const std::vector<Vec2>& left, const std::vector<Vec2>& right,
                     std::size_t columns, std::size_t resolution, Mesh3& flat) {
  for (std::size_t most = budget::kPetalSpans;;) {
    PetalRows fit = fit_petal_rows(axis, left, right, resolution, most);
    flat = petal_net(fit, columns, nullptr).tessellate(resolution, fit.mesh_rows);
    const std::size_t spans = fit.axis.size() - 1;
    if (spans <= 8 || !turns_over(flat)) return fit;
    most = std::max<std::size_t>(8, spans * 2 / 3);
  }
}

}  // namespace

std::size_t petal_triangles(const std::vector<Vec2>& axis, const std::vector<Vec2>& left,
                            const std::vector<Vec2>& right, std::size_t columns, std::size_t resolution) {
  Mesh3 flat;
  return 2 * resolution * (sheet_rows(axis, left, right, columns, resolution, flat).mesh_rows - 1);
}

PetalSurface build_petal(const std::vector<Vec2>& axis, const std::vector<Vec2>& left_stroke,
                         const std::vector<Vec2>& right_stroke, const std::vector<Modifier>& modifiers,
                         std::size_t columns, std::size_t resolution) {
  if (columns < 5 || columns % 2 == 0 || resolution < 2)
    throw std::invalid_argument("a petal's net needs an odd number of columns, at least 5, and 2 steps across");
  Mesh3 flat;
  PetalRows fit = sheet_rows(axis, left_stroke, right_stroke, columns, resolution, flat);
  const std::size_t along = fit.mesh_rows;
  PetalSurface out{petal_net(fit, columns, &modifiers), {}, {}, {}, std::move(fit)};
  const Mesh3 warped = out.surface.tessellate(resolution, along);
  // The flat layout as a paper cutout (FlatMesh: the ring first), so that the fold
  // analysis and folds of a cutout apply to it unchanged. The grid's base and tip rows
  // collapse to one point each (both edges start and end on the axis) and are welded;
  // the ring is the right edge (u = 1) from base to tip, then the left edge (u = 0)
  // back: counter-clockwise for a left stroke drawn on the axis's left.
  const auto n = static_cast<std::uint32_t>(resolution), w = n + 1, nv = static_cast<std::uint32_t>(along);
  auto index = [n, nv](std::uint32_t j, std::uint32_t i) -> std::uint32_t {
    if (j == 0) return 0;
    if (j == nv) return nv;
    if (i == n) return j;
    if (i == 0) return 2 * nv - j;
    return 2 * nv + (j - 1) * (n - 1) + (i - 1);
  };
  const std::size_t count = 2 * static_cast<std::size_t>(nv) + static_cast<std::size_t>(nv - 1) * (n - 1);
  out.layout.vertices.resize(count);
  out.layout.boundary_count = 2 * static_cast<std::size_t>(nv);
  out.mesh.positions.resize(count);
  out.mesh.normals.resize(count);
  out.mesh.uvs.resize(count);
  for (std::uint32_t j = 0; j <= nv; ++j)
    for (std::uint32_t i = 0; i <= n; ++i) {
      const std::uint32_t from = j * w + i, to = index(j, i);
      const bool edge = j == 0 || j == nv;  // the welded base or tip: its right-edge copy speaks for it
      if (edge && i != n) continue;
      out.layout.vertices[to] = {flat.positions[from].x, flat.positions[from].y};
      out.mesh.positions[to] = warped.positions[from];
      out.mesh.normals[to] = warped.normals[from];
      out.mesh.uvs[to] = warped.uvs[from];
    }
  for (std::uint32_t j = 0; j < nv; ++j)
    for (std::uint32_t i = 0; i < n; ++i) {
      const std::uint32_t a = index(j, i), b = index(j, i + 1), c = index(j + 1, i), d = index(j + 1, i + 1);
      for (Triangle t : {Triangle{a, b, d}, Triangle{a, d, c}})
        if (t[0] != t[1] && t[1] != t[2] && t[2] != t[0]) out.layout.triangles.push_back(t);
    }
  out.outline.assign(out.layout.vertices.begin(), out.layout.vertices.begin() + static_cast<std::ptrdiff_t>(nv) * 2);
  // Edges drawn on the wrong sides make a clockwise sheet, facing away: turned over, so
  // the layout is counter-clockwise as a cutout's is (the ring keeps its first vertex).
  out.mesh.triangles = out.layout.triangles;
  if (signed_area(out.outline) < 0) {
    reverse_ring(out.layout, out.mesh);
    out.outline.assign(out.layout.vertices.begin(), out.layout.vertices.begin() + static_cast<std::ptrdiff_t>(nv) * 2);
    for (Vec3& normal : out.mesh.normals) normal = normal * -1;
  }
  return out;
}

}  // namespace orchid

// Three-stroke petals and sepals (orchid paper section 3.3). Readings of the paper: the
// strokes are parameterised by arc length and matched at equal fractions; modifiers
// displace control points toward the viewer (+z), as Fig. 2 (C) pulls them "upwards".
#include "surface/petal.h"

#include <algorithm>
#include <cmath>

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

// The edge stroke joined to the axis's base and tip where it stops short of them.
std::vector<Vec2> joined(std::vector<Vec2> edge, const std::vector<Vec2>& axis) {
  const double scale = std::max(distance(axis.front(), axis.back()), 1e-12);
  if (distance(edge.front(), axis.front()) > 1e-9 * scale) edge.insert(edge.begin(), axis.front());
  if (distance(edge.back(), axis.back()) > 1e-9 * scale) edge.push_back(axis.back());
  return edge;
}

}  // namespace

PetalSurface build_petal(const std::vector<Vec2>& axis, const std::vector<Vec2>& left_stroke,
                         const std::vector<Vec2>& right_stroke, const std::vector<Modifier>& modifiers,
                         std::size_t rows, std::size_t columns, std::size_t resolution) {
  const std::vector<Vec2> left = joined(left_stroke, axis), right = joined(right_stroke, axis);
  const auto half = static_cast<double>(columns / 2);
  std::vector<Vec3> flat_net, net;
  for (std::size_t r = 0; r < rows; ++r) {
    const double t = static_cast<double>(r) / static_cast<double>(rows - 1);
    const Vec2 a = point_at_fraction(axis, t), l = point_at_fraction(left, t), rt = point_at_fraction(right, t);
    for (std::size_t c = 0; c < columns; ++c) {
      const double k = (static_cast<double>(c) - half) / half;  // -1 left edge .. 1 right edge
      const Vec2 p = k < 0 ? lerp(a, l, -k) : lerp(a, rt, k);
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
      flat_net.push_back({p.x, p.y, 0});
      net.push_back({p.x, p.y, z});
    }
  }
  PetalSurface out{BSplineSurface(rows, columns, net).clamped(), {}, {}, {}};
  const Mesh3 flat = BSplineSurface(rows, columns, flat_net).clamped().tessellate(resolution, resolution);
  const Mesh3 warped = out.surface.tessellate(resolution, resolution);
  // The flat layout as a paper cutout (FlatMesh: the ring first), so that the fold
  // analysis and folds of a cutout apply to it unchanged. The grid's base and tip rows
  // collapse to one point each (both edges start and end on the axis) and are welded;
  // the ring is the right edge (u = 1) from base to tip, then the left edge (u = 0)
  // back: counter-clockwise for a left stroke drawn on the axis's left.
  const auto n = static_cast<std::uint32_t>(resolution), w = n + 1;
  auto index = [n](std::uint32_t j, std::uint32_t i) -> std::uint32_t {
    if (j == 0) return 0;
    if (j == n) return n;
    if (i == n) return j;
    if (i == 0) return 2 * n - j;
    return 2 * n + (j - 1) * (n - 1) + (i - 1);
  };
  const std::size_t count = 2 * static_cast<std::size_t>(n) + static_cast<std::size_t>(n - 1) * (n - 1);
  out.layout.vertices.resize(count);
  out.layout.boundary_count = 2 * static_cast<std::size_t>(n);
  out.mesh.positions.resize(count);
  out.mesh.normals.resize(count);
  out.mesh.uvs.resize(count);
  for (std::uint32_t j = 0; j <= n; ++j)
    for (std::uint32_t i = 0; i <= n; ++i) {
      const std::uint32_t from = j * w + i, to = index(j, i);
      const bool edge = j == 0 || j == n;  // the welded base or tip: its right-edge copy speaks for it
      if (edge && i != n) continue;
      out.layout.vertices[to] = {flat.positions[from].x, flat.positions[from].y};
      out.mesh.positions[to] = warped.positions[from];
      out.mesh.normals[to] = warped.normals[from];
      out.mesh.uvs[to] = warped.uvs[from];
    }
  for (std::uint32_t j = 0; j < n; ++j)
    for (std::uint32_t i = 0; i < n; ++i) {
      const std::uint32_t a = index(j, i), b = index(j, i + 1), c = index(j + 1, i), d = index(j + 1, i + 1);
      for (Triangle t : {Triangle{a, b, d}, Triangle{a, d, c}})
        if (t[0] != t[1] && t[1] != t[2] && t[2] != t[0]) out.layout.triangles.push_back(t);
    }
  out.outline.assign(out.layout.vertices.begin(), out.layout.vertices.begin() + static_cast<std::ptrdiff_t>(n) * 2);
  // Edges drawn on the wrong sides make a clockwise sheet, facing away: turned over, so
  // the layout is counter-clockwise as a cutout's is (the ring keeps its first vertex).
  out.mesh.triangles = out.layout.triangles;
  if (signed_area(out.outline) < 0) {
    reverse_ring(out.layout, out.mesh);
    out.outline.assign(out.layout.vertices.begin(), out.layout.vertices.begin() + static_cast<std::ptrdiff_t>(n) * 2);
    for (Vec3& normal : out.mesh.normals) normal = normal * -1;
  }
  return out;
}

}  // namespace orchid

// Three-stroke petals and sepals (orchid paper section 3.3). Readings of the paper: the
// strokes are parameterised by arc length and matched at equal fractions; modifiers
// displace control points toward the viewer (+z), as Fig. 2 (C) pulls them "upwards".
#include "surface/petal.h"

#include <algorithm>
#include <cmath>

#include "geometry/polyline.h"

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
  out.flat = BSplineSurface(rows, columns, flat_net).clamped().tessellate(resolution, resolution);
  out.mesh = out.surface.tessellate(resolution, resolution);
  // The flat boundary: the right edge (u = 1) from base to tip, the left (u = 0) back,
  // which is counter-clockwise for a left stroke drawn on the axis's left.
  const std::size_t w = resolution + 1;
  for (std::size_t j = 0; j <= resolution; ++j) {
    const Vec3 p = out.flat.positions[j * w + resolution];
    out.outline.push_back({p.x, p.y});
  }
  for (std::size_t j = resolution + 1; j-- > 0;) {
    const Vec3 p = out.flat.positions[j * w];
    out.outline.push_back({p.x, p.y});
  }
  remove_repeated_points(out.outline);
  if (signed_area(out.outline) < 0) std::reverse(out.outline.begin(), out.outline.end());
  return out;
}

}  // namespace orchid

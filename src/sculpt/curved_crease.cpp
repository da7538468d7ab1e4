// A curved crease's blended hinge lines (sculpture paper sections 5 and 9).
#include "sculpt/curved_crease.h"

#include <algorithm>
#include <cmath>

#include "sculpt/fold_stretch.h"

namespace orchid {
namespace {

// (2 phi - sin 2 phi) / 4, by its series where the subtraction would cancel.
double g(double phi) {
  const double x = 2 * phi;
  if (x > 0.1) return (x - std::sin(x)) / 4;
  const double x2 = x * x;
  return x * x2 / 4 * (1.0 / 6 - x2 / 120 * (1 - x2 / 42 * (1 - x2 / 72)));
}

// The integral of 1 / (h^2 + s^2)^2 ds from s0 to s1 (s0 < s1, h >= 0), with s = h tan t:
// (G(t1) - G(t0)) / h^3, G(t) = t / 2 + sin(2 t) / 4. When s0 and s1 have one sign,
// G(t) = +-(pi / 4 - g(phi)) with phi = atan2(h, |s|), which keeps far segments'
// small weights exact; for h == 0 the limit (1 / s0^3 - 1 / s1^3) / 3.
double weight(double s0, double s1, double h) {
  if (s0 < 0 && s1 > 0) {
    auto G = [&](double s) {
      const double t = std::atan2(s, h);
      return t / 2 + std::sin(2 * t) / 4;
    };
    return (G(s1) - G(s0)) / (h * h * h);
  }
  if (h == 0) return (1 / (s0 * s0 * s0) - 1 / (s1 * s1 * s1)) / 3;
  const double near = std::min(std::fabs(s0), std::fabs(s1)), far = std::max(std::fabs(s0), std::fabs(s1));
  return (g(std::atan2(h, near)) - g(std::atan2(h, far))) / (h * h * h);
}

}  // namespace

HingeFrame hinge_frame(const std::vector<Vec2>& hinge, Vec2 p) {
  double total = 0;
  for (std::size_t k = 0; k + 1 < hinge.size(); ++k) total += distance(hinge[k], hinge[k + 1]);
  const double tiny = 1e-12 * total;
  Vec2 sum_normal{0, 0}, sum_foot{0, 0};
  double sum_weight = 0, sum_distance = 0;
  HingeFrame nearest;
  double nearest_d = INFINITY;
  for (std::size_t k = 0; k + 1 < hinge.size(); ++k) {
    const Vec2 a = hinge[k], d = hinge[k + 1] - a;
    const double len = length(d);
    if (len == 0) continue;
    const Vec2 u = d * (1 / len), n{-u.y, u.x};
    const double s = dot(p - a, u), b = dot(p - a, n), h = std::fabs(b);
    const double along = std::clamp(s, 0.0, len), d_seg = std::hypot(s - along, b);
    const Vec2 foot = a + u * along;
    if (d_seg < nearest_d) nearest_d = d_seg, nearest = {n, b, foot};
    if (h <= tiny && s >= -tiny && s <= len + tiny) return {n, 0, p};  // on the hinge: it stays put
    const double w = weight(-s, len - s, h <= tiny ? 0.0 : h);
    sum_normal = sum_normal + n * w;
    sum_foot = sum_foot + foot * w;
    sum_weight += w;
    sum_distance += w * b;
  }
  const double norm = length(sum_normal);
  // Normals that cancel (a point between the arms of a U-shaped crease): the nearest line.
  if (!(sum_weight > 0) || !(norm > 1e-9 * sum_weight)) return nearest;
  return {sum_normal * (1 / norm), sum_distance / sum_weight, sum_foot * (1 / sum_weight)};
}

Vec2 hinge_foot(const std::vector<Vec2>& hinge, Vec2 p) { return hinge_frame(hinge, p).foot; }

void apply_curved_crease(const std::vector<Vec2>& hinge, double angle, double plane_z, const std::vector<Vec2>& flat,
                         const std::vector<char>& moving, std::vector<Vec3>& positions) {
  const double c = std::cos(angle), sn = std::sin(angle);
  const Vec3 up{0, 0, 1};
  for (std::size_t i = 0; i < flat.size(); ++i) {
    if (!moving[i]) continue;
    const HingeFrame f = hinge_frame(hinge, flat[i]);
    const Vec2 foot = flat[i] - f.normal * f.distance;
    const Vec3 foot3{foot.x, foot.y, plane_z}, n{f.normal.x, f.normal.y, 0};
    // The vertex turns about the line through foot along n's perpendicular: n toward up.
    const Vec3 offset = positions[i] - foot3;
    const double on = dot(offset, n), oz = offset.z;
    const Vec3 along = offset - n * on - up * oz;
    positions[i] = foot3 + along + n * (on * c - oz * sn) + up * (on * sn + oz * c);
  }
}

double curved_crease_stretch(const std::vector<Vec2>& hinge, double angle, double plane_z, const FlatMesh& flat,
                             const std::vector<char>& moving, const std::vector<Vec3>& unfolded) {
  std::vector<Vec3> once = unfolded;
  apply_curved_crease(hinge, angle, plane_z, flat.vertices, moving, once);
  return worst_stretch(flat, once);
}

}  // namespace orchid

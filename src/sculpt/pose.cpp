// Rotations, the trackball and mirror copies of parts about the head (sculpture paper
// section 8.3).
#include "sculpt/pose.h"

#include <algorithm>
#include <cmath>

#include "base/quote.h"
#include "geometry/ring_order.h"

namespace orchid {

Rotation Rotation::operator*(const Rotation& o) const {
  Rotation r;
  for (int i = 0; i < 3; ++i) {
    const Vec3 row = rows[static_cast<std::size_t>(i)];
    const Vec3 column[3] = {{o.rows[0].x, o.rows[1].x, o.rows[2].x},
                            {o.rows[0].y, o.rows[1].y, o.rows[2].y},
                            {o.rows[0].z, o.rows[1].z, o.rows[2].z}};
    r.rows[static_cast<std::size_t>(i)] = {dot(row, column[0]), dot(row, column[1]), dot(row, column[2])};
  }
  return r;
}

Rotation axis_rotation(Vec3 a, double radians) {
  const double c = std::cos(radians), s = std::sin(radians), k = 1 - c;
  Rotation r;
  r.rows[0] = {c + a.x * a.x * k, a.x * a.y * k - a.z * s, a.x * a.z * k + a.y * s};
  r.rows[1] = {a.y * a.x * k + a.z * s, c + a.y * a.y * k, a.y * a.z * k - a.x * s};
  r.rows[2] = {a.z * a.x * k - a.y * s, a.z * a.y * k + a.x * s, c + a.z * a.z * k};
  return r;
}

Vec2 part_direction(const Part& part, Vec2 head) {
  Vec2 sum{0, 0};
  for (const Vec3& p : part.mesh.positions) sum = sum + Vec2{p.x, p.y};
  if (part.mesh.positions.empty()) return {0, 0};
  return sum * (1.0 / static_cast<double>(part.mesh.positions.size())) - head;
}

std::optional<Rotation> yaw_pitch_rotation(Vec3 across, double yaw_degrees, double pitch_degrees) {
  const Rotation yaw = axis_rotation({0, 0, 1}, yaw_degrees * M_PI / 180);
  if (pitch_degrees == 0) return yaw;
  const double len = length(across);
  if (!(len > 0)) return std::nullopt;
  return axis_rotation(yaw(across * (1 / len)), pitch_degrees * M_PI / 180) * yaw;
}

Rotation trackball_rotation(Vec2 from, Vec2 to, double radius) {
  auto on_ball = [radius](Vec2 p) {
    const double r2 = radius * radius, d2 = dot(p, p);
    // Inside r / sqrt(2) the ball, beyond it Bell's sheet z = r^2 / (2 |p|); they meet there.
    return Vec3{p.x, p.y, d2 <= r2 / 2 ? std::sqrt(r2 - d2) : r2 / (2 * std::sqrt(d2))};
  };
  const Vec3 a = normalized(on_ball(from)), b = normalized(on_ball(to));
  const Vec3 axis = cross(a, b);
  const double s = length(axis);
  if (!(s > 1e-12)) return {};
  return axis_rotation(axis * (1 / s), std::atan2(s, dot(a, b)));
}

std::optional<Rotation> requested_rotation(const Operation& op, const RotateOp& rotate, const Part& part, Vec2 head,
                                           Problems& problems) {
  if (rotate.trackball) {
    const Vec3 pivot{head.x, head.y, 0};
    double reach = 0;
    for (const Vec3& p : part.mesh.positions) reach = std::max(reach, length(p - pivot));
    const auto& [from, to] = *rotate.trackball;
    return trackball_rotation(from - head, to - head, reach);
  }
  std::optional<Rotation> r = yaw_pitch_rotation(part.across, rotate.yaw, rotate.pitch);
  if (!r) refuse_centred(op, part, "tip it in: use a \"trackball\"", problems);
  return r;
}

void refuse_centred(const Operation& op, const Part& part, const std::string& what, Problems& problems) {
  op.problem(problems, op.offset, quoted_input(part.id) + " is centred on the head, so it has no direction to " + what);
}

void rotate_part(Part& part, Vec3 pivot, const Rotation& rotation) {
  for (Vec3& p : part.mesh.positions) p = pivot + rotation(p - pivot);
  for (Vec3& n : part.mesh.normals) n = rotation(n);
  part.heading = rotation(part.heading);
  part.across = rotation(part.across);
}

Part mirrored_part(const Part& part, Vec2 head) {
  Part copy = part;
  const double axis2 = 2 * head.x;
  for (Vec3& p : copy.mesh.positions) p.x = axis2 - p.x;
  for (Vec3& n : copy.mesh.normals) n.x = -n.x;
  for (Vec2& p : copy.flat.vertices) p.x = axis2 - p.x;
  // The mirror runs the ring clockwise and turns every face over: both put back.
  reverse_ring(copy.flat, copy.mesh);
  copy.folds.clear();
  copy.creases.clear();
  // A mirror is not a rotation: across = heading x view axis changes sign with it.
  copy.heading.x = -copy.heading.x;
  copy.across = {copy.across.x, -copy.across.y, -copy.across.z};
  const std::size_t ring = copy.flat.boundary_count;
  if (ring > 0)
    copy.analysis = analyze_folds({copy.flat.vertices.begin(), copy.flat.vertices.begin() + static_cast<std::ptrdiff_t>(ring)}, head);
  return copy;
}

}  // namespace orchid

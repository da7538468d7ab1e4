// Posing parts about the flower head (sculpture paper section 8.3): rotations that never
// twist a part about its own length, the virtual trackball for those who want every
// rotation, and the mirror copy that gives the flower its bilateral symmetry (section 8).
// The arrange, which poses a sepal and a petal with copies of each, is sculpt/arrange.h.
#pragma once

#include <array>
#include <optional>
#include <string>

#include "base/problems.h"
#include "document/operation.h"
#include "geometry/vec.h"
#include "sculpt/part.h"

namespace orchid {

// A rotation as a 3x3 matrix (rows), applied to column vectors.
struct Rotation {
  std::array<Vec3, 3> rows{Vec3{1, 0, 0}, Vec3{0, 1, 0}, Vec3{0, 0, 1}};
  Vec3 operator()(Vec3 v) const { return {dot(rows[0], v), dot(rows[1], v), dot(rows[2], v)}; }
  Rotation operator*(const Rotation& o) const;  // this after o
};

// By `radians` about the unit `axis`, right-handed (Rodrigues' formula).
Rotation axis_rotation(Vec3 axis, double radians);

// Where a part points from the head, in the flower's face: the mean of its vertices,
// less the head, in canvas x and y.
Vec2 part_direction(const Part& part, Vec2 head);

// Yaw swings a part round the head in the flower's face (about the view axis, positive
// counter-clockwise as the viewer sees it); pitch then tips it toward the viewer, about
// `across`, the line through the head across the part (Part::across: its heading x the
// view axis), turned by the yaw. Together they are the azimuth and elevation of a camera
// without roll: the part never turns about its own length, the "twist" section 8.3
// leaves out, and pitches about one line add up. nullopt when a pitch is asked of a part
// with no `across` (centred on the head).
std::optional<Rotation> yaw_pitch_rotation(Vec3 across, double yaw_degrees, double pitch_degrees);

// The virtual trackball (section 8.3's "power feature"; Bell's form): `from` and `to`,
// relative to the head, lie on a ball of `radius` about it, or beyond its rim on the
// hyperbolic sheet that joins it smoothly; the rotation takes the one to the other.
Rotation trackball_rotation(Vec2 from, Vec2 to, double radius);

// The rotation a rotate operation asks of `part`: its trackball drag, on a ball about
// the head as large as the part's reach of it, or its yaw and pitch. nullopt, the problem
// placed at the operation, when a pitch is asked of a part centred on the head.
std::optional<Rotation> requested_rotation(const Operation& op, const RotateOp& rotate, const Part& part, Vec2 head,
                                           Problems& problems);

// The problem that `part`, centred on the head, has no direction to `what`, at `op`.
void refuse_centred(const Operation& op, const Part& part, const std::string& what, Problems& problems);

// Turns the posed surface, and the part's heading and across, about `pivot`; the flat
// layout and its analysis are the part's own and do not move.
void rotate_part(Part& part, Vec3 pivot, const Rotation& rotation);

// The part mirrored about the vertical line x = head.x, posed surface and flat layout
// alike, turned so that its triangles and ring stay counter-clockwise, with its own fold
// analysis. Its fold records and creases stay with the original (the copy's analysis has
// no creases to number them by).
Part mirrored_part(const Part& part, Vec2 head);

}  // namespace orchid

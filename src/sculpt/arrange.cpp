// The sepals and petals set round the head by an arrange.
#include "sculpt/arrange.h"

#include <cmath>

#include "sculpt/pose.h"

namespace orchid {
namespace {

// Points the part at `degrees` from the canvas's +y, counter-clockwise, about the head;
// false if it has no heading.
bool yaw_to(Part& part, Vec2 head, double degrees) {
  if (length(part.heading) == 0) return false;
  const double now = std::atan2(-part.heading.x, part.heading.y) * 180 / M_PI;
  rotate_part(part, {head.x, head.y, 0}, axis_rotation({0, 0, 1}, (degrees - now) * M_PI / 180));
  return true;
}

}  // namespace

std::optional<Arrangement> arrange_parts(const Operation& op, const ArrangeOp& arrange, Part& sepal, Part& petal,
                                         Vec2 head, Problems& problems) {
  // The petal turns to its angle on the side it was drawn, and its mirror takes the other.
  const double side = petal.heading.x > 0 ? -1 : 1;
  if (!yaw_to(sepal, head, 0)) {
    refuse_centred(op, sepal, "point up as the dorsal sepal", problems);
    return std::nullopt;
  }
  if (!yaw_to(petal, head, side * arrange.petal_angle)) {
    refuse_centred(op, petal, "stand at the petals' angle", problems);
    return std::nullopt;
  }
  Part lateral = sepal;
  yaw_to(lateral, head, arrange.sepal_angle);
  Part right = mirrored_part(lateral, head);
  return Arrangement{std::move(lateral), std::move(right), mirrored_part(petal, head)};
}

}  // namespace orchid

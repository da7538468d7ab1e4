// A part's heading from the head, and the line across it.
#include "flower/heading.h"

#include <algorithm>

#include "sculpt/pose.h"

namespace orchid {

void set_heading(Part& part, const Component& c, Vec2 head) {
  Vec2 d;
  if (c.surface == SurfaceKind::ThreeStroke) {
    d = c.axis.points.back() - c.axis.points.front();
  } else {
    double reach = 0;
    for (const Vec3& p : part.mesh.positions) reach = std::max(reach, distance(Vec2{p.x, p.y}, head));
    d = part_direction(part, head);
    if (!(length(d) > kCentred * reach)) d = {0, 0};
  }
  if (!(length(d) > 0)) return;
  part.heading = normalized(Vec3{d.x, d.y, 0});
  part.across = normalized(cross(part.heading, Vec3{0, 0, 1}));
}

}  // namespace orchid

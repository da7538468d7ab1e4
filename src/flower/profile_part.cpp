// A labellum from its profile.
#include "flower/profile_part.h"

#include <algorithm>
#include <cmath>

#include "flower/new_part.h"
#include "sculpt/snap.h"
#include "surface/labellum.h"

namespace orchid {

std::optional<Part> build_profile_part(const Document& doc, const Component& c, const std::vector<ShapingOp>& ops,
                                       double plane_z, Problems& problems) {
  if (!ops.empty()) {
    ops[0].op->problem(problems, ops[0].op->offset,
                       "a labellum built from its profile is not flat and cannot be folded (draw it as an "
                       "\"outline\" to fold it into shape)");
    return std::nullopt;
  }
  double ymin = INFINITY, ymax = -INFINITY;
  for (Vec2 p : c.profile.points) ymin = std::min(ymin, p.y), ymax = std::max(ymax, p.y);
  if (!(ymax - ymin > 0)) {
    doc.problem(problems, c.profile.offset, c.id, "the profile has no height: draw the labellum's outline seen from the front");
    return std::nullopt;
  }
  Part part = new_part(c, SurfaceKind::Profile);
  part.mesh = build_labellum(c.profile.points, c.ripple_height, c.ripple_count, c.depth);
  for (Vec3& p : part.mesh.positions) p.z += plane_z;
  // The profile closed across its top bounds the labellum seen from the front: its
  // point nearest the head goes onto the head (nothing moves when the head is inside).
  if (c.snap) snap_to_head(part.mesh, c.profile.points, doc.head);
  return part;
}

}  // namespace orchid

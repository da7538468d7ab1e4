// Snap to the flower head (sculpture paper section 8.3).
#include "sculpt/snap.h"

#include "geometry/polyline.h"

namespace orchid {

Vec2 snap_translation(const std::vector<Vec2>& ring, Vec2 head) {
  if (ring.size() < 3 || point_in_ring(ring, head)) return {0, 0};
  return head - nearest_point_on_ring(ring, head);
}

void snap_to_head(Mesh3& mesh, const std::vector<Vec2>& ring, Vec2 head) {
  const Vec2 t = snap_translation(ring, head);
  for (Vec3& p : mesh.positions) p = {p.x + t.x, p.y + t.y, p.z};
}

}  // namespace orchid

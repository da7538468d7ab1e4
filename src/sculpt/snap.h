// Snapping a part to the flower head, sculpture paper section 8.3: "a simple
// translation of the tepal by a vector formed between the origin and the closest
// point on the tepal".
#pragma once

#include <vector>

#include "geometry/mesh.h"
#include "geometry/vec.h"

namespace orchid {

// The translation that puts the point of the region inside `ring` nearest to `head`
// onto the head: zero when the head is already inside.
Vec2 snap_translation(const std::vector<Vec2>& ring, Vec2 head);

// Moves the mesh across the canvas by the snap translation of `ring` (the part's
// outline as seen from the front) to `head`.
void snap_to_head(Mesh3& mesh, const std::vector<Vec2>& ring, Vec2 head);

}  // namespace orchid

// Turning a flat layout's ring round: shared by a petal drawn with its edges swapped and
// by a mirrored copy, whose rings both come out clockwise.
#pragma once

#include "geometry/mesh.h"

namespace orchid {

// Walks the ring (the first boundary_count vertices of `flat`) backwards from the same
// first vertex, renumbering those vertices in `flat` and, vertex for vertex, in `mesh`
// (which shares the layout's numbering for its first flat.vertices.size() vertices),
// and turns every triangle of both over. With no ring, it only turns `mesh`'s triangles.
void reverse_ring(FlatMesh& flat, Mesh3& mesh);

}  // namespace orchid

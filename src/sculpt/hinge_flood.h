// The side of a curved crease a piece lies on, as vertices of a part's level-of-detail
// mesh: flooded through the mesh's edges, never across the crease's hinge polyline (as
// sculpt/mesh_flood.h floods up to a straight axis).
#pragma once

#include <vector>

#include "cutout/fold_analysis.h"
#include "geometry/mesh.h"
#include "geometry/mesh_adjacency.h"
#include "geometry/vec.h"

namespace orchid {

// Which vertices of `flat` (whose first boundary_count vertices are the ring) the crease
// piece `area` holds: flooded from the ring vertices of its stretch through the edges
// `next` lists, never across the polyline `hinge` (an edge that crosses a segment or
// passes through a bend counts as crossing). Vertices on the hinge (within 1e-12 of its
// length) are counted but not flooded from; they stay put however they are counted.
std::vector<char> vertices_off_hinge(const FlatMesh& flat, const VertexNeighbours& next, const FoldableArea& area,
                                     const std::vector<Vec2>& hinge);

}  // namespace orchid

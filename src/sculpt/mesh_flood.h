// The side of a fold axis an area lies on, as vertices of a part's level-of-detail mesh
// (sculpture paper section 6.4: the vertices a fold moves): flooded through the mesh's
// edges, never across the axis, so that it needs no point in polygon.
#pragma once

#include <cstdint>
#include <vector>

#include "cutout/fold_analysis.h"
#include "geometry/mesh.h"
#include "geometry/mesh_adjacency.h"
#include "geometry/vec.h"

namespace orchid {

// Which vertices of `flat` (whose first boundary_count vertices are the ring the area's
// stretch counts in) `area` holds: flooded from the ring vertices of its stretch of the
// ring through the edges `next` lists (geometry/mesh_adjacency.h's vertex_neighbours), never across the axis (the segment `from` ->
// `to`), so it costs O(the area's vertices). Vertices on the axis itself stay put however
// they are counted. One flag per vertex of `flat`; all of them for a whole area; for the
// default axis's side (FoldableArea::side), those strictly on that side of the axis line.
std::vector<char> vertices_in(const FlatMesh& flat, const VertexNeighbours& next, const FoldableArea& area, Vec2 from, Vec2 to);

}  // namespace orchid

// Every vertex's distance to the ring of a mesh, for the column's inflation: d in the
// height of a circle about the chordal axis (surface/column.h).
#pragma once

#include <cstddef>
#include <vector>

#include "geometry/mesh_adjacency.h"
#include "geometry/vec.h"

namespace orchid {

// The distance from each of `vertices` to the ring (the first `ring_size` of them, in
// order, a closed polyline), 0 on it, given the mesh's vertex neighbours
// (geometry/mesh_adjacency.h). A Dijkstra sweep through the mesh hands each vertex's
// nearest ring edge on to its neighbours, who try it and the edges either side of it:
// O(V log V), where asking a grid of the ring's edges costs a deep vertex every edge
// within its depth (O(V^1.5) on a disc). It is exact wherever the nearest edge is
// reached through nearer vertices, which is everywhere on a fine lattice but for ties
// between far parts of the ring. A vertex no ring vertex reaches through the mesh gets 0.
std::vector<double> ring_distances(const std::vector<Vec2>& vertices, std::size_t ring_size,
                                   const VertexNeighbours& next);

}  // namespace orchid

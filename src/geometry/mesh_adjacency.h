// Adjacency of a triangle list: the vertices next to each vertex, and the triangle across
// each edge. The one place these are built: for the fold analysis's triangle dual, the
// column's chordal axis and smoothing, and the folds' flood through a part
// (sculpt/mesh_flood.h).
#pragma once

#include <array>
#include <cstddef>
#include <cstdint>
#include <vector>

#include "geometry/mesh.h"

namespace orchid {

// "No neighbour": the triangle across an edge that only one triangle has.
inline constexpr std::uint32_t kNone = UINT32_MAX;

// next[v]: the vertices joined to v by a triangle's edge, with repeats, in this order:
// for each triangle t in turn and each k in 0, 1, 2, next[t[k]] gets t[k + 1] and then
// next[t[k + 1]] gets t[k] (k + 1 taken mod 3). An edge two triangles share is listed
// twice in each end's list; orders of summation over a list follow from the triangles'.
// `vertex_count` is at least one more than the largest index. O(V + F).
using VertexNeighbours = std::vector<std::vector<std::uint32_t>>;
VertexNeighbours vertex_neighbours(const std::vector<Triangle>& triangles, std::size_t vertex_count);

// across[t][k]: the triangle sharing edge k of t (from t[k] to t[k + 1], either way
// round), or kNone when no other triangle has that edge. Where more than two triangles
// share an edge (never in a triangulation), each later one is linked to the first and
// the first to the last. O(F) expected (a hash map of edges).
using TriangleNeighbours = std::vector<std::array<std::uint32_t, 3>>;
TriangleNeighbours triangle_neighbours(const std::vector<Triangle>& triangles);

// A key for the undirected edge {u, v}: the same for (u, v) and (v, u).
inline std::uint64_t undirected_edge_key(std::uint32_t u, std::uint32_t v) {
  return std::uint64_t{u < v ? u : v} << 32 | (u < v ? v : u);
}

}  // namespace orchid

// Vertex and triangle adjacency of a triangle list. See mesh_adjacency.h.
#include "geometry/mesh_adjacency.h"

#include <unordered_map>
#include <utility>

namespace orchid {

VertexNeighbours vertex_neighbours(const std::vector<Triangle>& triangles, std::size_t vertex_count) {
  VertexNeighbours next(vertex_count);
  for (const Triangle& t : triangles)
    for (int k = 0; k < 3; ++k) next[t[k]].push_back(t[(k + 1) % 3]), next[t[(k + 1) % 3]].push_back(t[k]);
  return next;
}

TriangleNeighbours triangle_neighbours(const std::vector<Triangle>& triangles) {
  TriangleNeighbours across(triangles.size(), {kNone, kNone, kNone});
  // Each edge seen so far -> the first triangle that has it, and which of its edges it is.
  std::unordered_map<std::uint64_t, std::pair<std::uint32_t, int>> open;
  open.reserve(2 * triangles.size());
  for (std::uint32_t t = 0; t < triangles.size(); ++t)
    for (int k = 0; k < 3; ++k) {
      const auto key = undirected_edge_key(triangles[t][k], triangles[t][(k + 1) % 3]);
      const auto [it, inserted] = open.try_emplace(key, t, k);
      if (!inserted) {
        across[t][k] = it->second.first;
        across[it->second.first][it->second.second] = t;
      }
    }
  return across;
}

}  // namespace orchid

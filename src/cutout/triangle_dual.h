// The dual graph of a boundary-only triangulation (sculpture paper section 5, after
// Teddy, Igarashi et al. 1999): a node for each triangle, a link across each edge two
// triangles share. An edge with no link is on the silhouette. Teddy's classes, its
// pruning, the fold axes' chains and the column's chordal axis all walk this graph; once
// pruning has cut triangles away, a walk sees only the kept ones.
#pragma once

#include <cstdint>
#include <optional>
#include <utility>
#include <vector>

#include "geometry/mesh.h"
#include "geometry/mesh_adjacency.h"

namespace orchid {

struct TriangleDual {
  // neighbour[t][k]: the triangle across edge k of t (t[k] -> t[k + 1]), kNone on the ring.
  TriangleNeighbours neighbour;
};

// The dual of `mesh`'s triangles (geometry/mesh_adjacency.h). O(triangles).
TriangleDual triangle_dual(const FlatMesh& mesh);

// Whether triangle t is kept: pruned[t] == 0 (a t past the end of `pruned` is kept, so
// that an empty `pruned` keeps every triangle).
inline bool is_kept(const std::vector<char>& pruned, std::uint32_t t) { return t >= pruned.size() || !pruned[t]; }

// The triangle across edge k of t when it is kept, else kNone.
std::uint32_t kept_neighbour(const TriangleDual& dual, const std::vector<char>& pruned, std::uint32_t t, int k);

// How many edges of t have no kept triangle across them: its silhouette edges, once the
// pruned triangles are cut away (all of them on the ring when nothing is pruned).
int silhouette_edges(const TriangleDual& dual, const std::vector<char>& pruned, std::uint32_t t);

// One step of a walk through the kept triangles: the triangle entered, and the edge of
// the one left that the step crosses.
struct DualStep {
  std::uint32_t to = kNone;
  int edge = 0;
};

// The step from triangle `from` to a kept neighbour other than `prev` (kNone at the
// start of a walk). Of two such neighbours, the one across the later edge (2 before 1
// before 0): a walk along a chain has only one, and the walks from a terminal, which
// have none to come back to, have always gone that way. nullopt at a dead end.
std::optional<DualStep> step_from(const TriangleDual& dual, const std::vector<char>& pruned, std::uint32_t from,
                                  std::uint32_t prev);

// Edge k of triangle t, as its two vertices (t[k], t[k + 1]): in a boundary-only
// triangulation, two ring indices.
std::pair<std::uint32_t, std::uint32_t> triangle_edge(const FlatMesh& mesh, std::uint32_t t, int k);

}  // namespace orchid

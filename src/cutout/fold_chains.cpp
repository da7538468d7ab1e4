// Chains of the pruned Teddy triangulation (sculpture paper section 6.2). See
// fold_chains.h.
#include "cutout/fold_chains.h"

#include <algorithm>
#include <optional>

namespace orchid {
namespace {

// The chain from triangle `from` across its edge k, to the first triangle that is not
// a sleeve.
FoldChain walk(const TeddyTriangulation& teddy, const TriangleDual& dual, std::uint32_t from, int k) {
  FoldChain c{from, kNone, {triangle_edge(teddy.mesh, from, k)}};
  std::uint32_t prev = from, cur = kept_neighbour(dual, teddy.pruned, from, k);
  while (teddy.reclassified[cur] == TriangleClass::Sleeve) {
    const std::optional<DualStep> step = step_from(dual, teddy.pruned, cur, prev);
    if (!step) break;
    c.edges.push_back(triangle_edge(teddy.mesh, cur, step->edge));
    prev = cur, cur = step->to;
  }
  c.end = cur;
  return c;
}

}  // namespace

std::vector<FoldChain> fold_chains(const TeddyTriangulation& teddy, const TriangleDual& dual) {
  const auto count = static_cast<std::uint32_t>(teddy.mesh.triangles.size());
  bool any_junction = false;
  for (std::uint32_t t = 0; t < count; ++t)
    any_junction |= !teddy.pruned[t] && teddy.reclassified[t] == TriangleClass::Junction;

  std::vector<FoldChain> chains;
  for (std::uint32_t t = 0; t < count; ++t) {
    if (teddy.pruned[t]) continue;
    const bool junction = teddy.reclassified[t] == TriangleClass::Junction;
    const bool lone_terminal = !any_junction && teddy.reclassified[t] == TriangleClass::Terminal;
    if (!junction && !lone_terminal) continue;
    for (int k = 0; k < 3; ++k) {
      if (kept_neighbour(dual, teddy.pruned, t, k) == kNone) continue;
      FoldChain c = walk(teddy, dual, t, k);
      if (!junction && c.end < t) continue;  // the same lone chain, walked from its other end
      chains.push_back(std::move(c));
    }
  }
  return chains;
}

}  // namespace orchid

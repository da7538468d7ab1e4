// Chains of the pruned Teddy triangulation (sculpture paper section 6.2): the runs of
// sleeves between junctions and terminals, along which the fold axes are sought. The
// edges a chain crosses measure the sheet's width along it.
#pragma once

#include <cstdint>
#include <utility>
#include <vector>

#include "cutout/teddy_pruning.h"
#include "cutout/triangle_dual.h"

namespace orchid {

struct FoldChain {
  std::uint32_t begin = 0, end = 0;  // the triangles at either end (begin is where it was walked from)
  // The edges crossed, from begin's on, as ring indices.
  std::vector<std::pair<std::uint32_t, std::uint32_t>> edges;
};

// The chains of the kept triangles: from each junction, in triangle order, across each
// of its edges (0, 1, 2) that has a kept triangle beyond, through sleeves to a terminal
// or the next junction; so a chain between two junctions is listed once from each end.
// With no junction left after pruning, the chains from the terminals instead, each
// listed once, from the end with the lower index.
std::vector<FoldChain> fold_chains(const TeddyTriangulation& teddy, const TriangleDual& dual);

}  // namespace orchid

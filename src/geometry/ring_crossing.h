// Finding where an outline crosses or touches itself, to tell the user where.
#pragma once

#include <cstddef>
#include <optional>
#include <vector>

#include "geometry/vec.h"

namespace orchid {

struct RingCrossing {
  std::size_t edge_a = 0, edge_b = 0;  // edge i joins point i and point i+1 (mod n); edge_a < edge_b
  Vec2 where;                          // a point the two edges share
};

// The crossing with the smallest (edge_a, edge_b) among the edges that meet where they
// should not: non-neighbours that touch or cross, and neighbours that fold back over
// each other. Edges are bucketed in a uniform grid (geometry/segment_grid.h), so an
// outline of short, evenly spaced edges costs O(n); the pair tests are capped at 5e7,
// after which the best so far is returned (the grid's cells are searched in a fixed
// order, so that too is the same every time), so a hostile outline cannot hang it.
// nullopt when the ring is simple (or, past the cap, when no crossing was found yet).
std::optional<RingCrossing> find_ring_crossing(const std::vector<Vec2>& ring);

}  // namespace orchid

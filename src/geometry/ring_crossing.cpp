// Locating a self-crossing of an outline (the check itself is CGAL::is_simple_2,
// in cgal/cgal.cpp; this says where, for the error message).
#include "geometry/ring_crossing.h"

#include <algorithm>
#include <utility>

#include "geometry/ring_index.h"
#include "geometry/segment_grid.h"

namespace orchid {
namespace {

int orientation(Vec2 a, Vec2 b, Vec2 c) {
  const double d = cross(b - a, c - a);
  return (d > 0) - (d < 0);
}

bool on_segment(Vec2 a, Vec2 b, Vec2 p) {
  return std::min(a.x, b.x) <= p.x && p.x <= std::max(a.x, b.x) && std::min(a.y, b.y) <= p.y &&
         p.y <= std::max(a.y, b.y);
}

// Whether segments ab and cd share a point, and one such point.
std::optional<Vec2> segments_meet(Vec2 a, Vec2 b, Vec2 c, Vec2 d) {
  const int o1 = orientation(a, b, c), o2 = orientation(a, b, d);
  const int o3 = orientation(c, d, a), o4 = orientation(c, d, b);
  if (o1 != o2 && o3 != o4 && o1 != 0 && o2 != 0 && o3 != 0 && o4 != 0) {
    const double t = cross(c - a, d - c) / cross(b - a, d - c);
    return lerp(a, b, t);
  }
  if (o1 == 0 && on_segment(a, b, c)) return c;
  if (o2 == 0 && on_segment(a, b, d)) return d;
  if (o3 == 0 && on_segment(c, d, a)) return a;
  if (o4 == 0 && on_segment(c, d, b)) return b;
  return std::nullopt;
}

}  // namespace

std::optional<RingCrossing> find_ring_crossing(const std::vector<Vec2>& ring) {
  const std::size_t n = ring.size();
  if (n < 3) return std::nullopt;
  auto edge = [&](std::size_t i) { return std::pair{ring[i], ring[(i + 1) % n]}; };

  std::optional<RingCrossing> best;
  auto consider = [&](std::size_t i, std::size_t j, Vec2 where) {
    if (i > j) std::swap(i, j);
    if (!best || std::pair{i, j} < std::pair{best->edge_a, best->edge_b}) best = RingCrossing{i, j, where};
  };

  // Neighbours share a point by construction; they are wrong only when the ring
  // doubles back along itself.
  for (std::size_t i = 0; i < n; ++i) {
    const Vec2 a = ring[i], b = ring[(i + 1) % n], c = ring[(i + 2) % n];
    if (cross(b - a, c - b) == 0 && dot(b - a, c - b) < 0) consider(i, (i + 1) % n, b);
  }

  // Edges that meet share a cell of a grid whose cells are about an edge long.
  double total = 0;
  std::vector<Segment> edges;
  for (std::size_t i = 0; i < n; ++i) {
    total += distance(ring[i], ring[(i + 1) % n]);
    edges.push_back({ring[i], ring[(i + 1) % n]});
  }
  const SegmentGrid grid(std::move(edges), {}, total / static_cast<double>(n));
  // Many long edges through one cell would make this quadratic; past a budget of pair
  // tests the answer is the best crossing found so far (or none: the caller then says
  // only that the outline crosses itself).
  std::size_t budget = 50'000'000;
  for (std::size_t k = 0; k < grid.cell_count(); ++k) {
    const SegmentGrid::Cell cell = grid.cell(k);
    for (std::size_t p = 0; p < cell.size(); ++p) {
      if (budget < cell.size()) return best;
      budget -= cell.size();
      for (std::size_t q = p + 1; q < cell.size(); ++q) {
        const std::size_t i = cell.first[p], j = cell.first[q];          // i < j
        if (ring_neighbours(cell.first[p], cell.first[q], n)) continue;  // handled above
        auto [a, b] = edge(i);
        auto [c, d] = edge(j);
        if (auto where = segments_meet(a, b, c, d)) consider(i, j, *where);
      }
    }
  }
  return best;
}

}  // namespace orchid

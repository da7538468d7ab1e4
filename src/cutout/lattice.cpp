// Interior lattice for the cutout's level of detail (sculpture paper section 6.6).
#include "cutout/lattice.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <utility>

#include "geometry/segment_grid.h"

namespace orchid {

double estimate_lattice_points(double area, double spacing) {
  return std::fabs(area) / (spacing * spacing * std::sqrt(3.0) / 2.0);
}

std::vector<Vec2> interior_lattice(const std::vector<Vec2>& ring, double spacing, double clearance,
                                   const std::vector<Segment>& keep_clear) {
  std::vector<Vec2> points;
  const std::size_t n = ring.size();
  if (n < 3 || !(spacing > 0)) return points;
  const double row_height = spacing * std::sqrt(3.0) / 2.0;

  // Scanline: each edge is filed under the rows its y range crosses, with the
  // half-open rule (a.y > y) != (b.y > y) so a vertex on a row counts once.
  Box2 box;
  for (Vec2 p : ring) box.add(p);
  const auto first_row = static_cast<std::int64_t>(std::ceil(box.lo.y / row_height));
  const auto last_row = static_cast<std::int64_t>(std::floor(box.hi.y / row_height));
  if (last_row < first_row) return points;
  std::vector<std::vector<double>> crossings(static_cast<std::size_t>(last_row - first_row + 1));
  for (std::size_t i = 0; i < n; ++i) {
    const Vec2 a = ring[i], b = ring[(i + 1) % n];
    const auto r0 = static_cast<std::int64_t>(std::ceil(std::min(a.y, b.y) / row_height));
    const auto r1 = static_cast<std::int64_t>(std::floor(std::max(a.y, b.y) / row_height));
    for (auto r = std::max(r0, first_row); r <= std::min(r1, last_row); ++r) {
      const double y = static_cast<double>(r) * row_height;
      if ((a.y > y) == (b.y > y)) continue;
      crossings[static_cast<std::size_t>(r - first_row)].push_back(a.x + (y - a.y) * (b.x - a.x) / (b.y - a.y));
    }
  }

  // The clearance test asks a grid of the ring's edges whose cells are at least
  // `clearance` wide, so that it searches only the 3 x 3 cells around a point (the
  // grid coarsens them where the box would need more than 4 cells per edge: a long,
  // thin, diagonal outline).
  std::vector<Segment> edges;
  for (std::size_t i = 0; i < n; ++i) edges.push_back({ring[i], ring[(i + 1) % n]});
  edges.insert(edges.end(), keep_clear.begin(), keep_clear.end());
  // Cells no smaller than the box shared among 4 per edge, as they were before the grid
  // was shared: finer ones cost more to walk than they save (BM_CutoutSurface).
  const double box_area = std::max(box.size().x * box.size().y, 1e-300);
  const double cell = std::max({clearance, spacing, std::sqrt(box_area / (4.0 * static_cast<double>(n)))});
  const SegmentGrid to_ring(std::move(edges), box, cell);

  for (auto r = first_row; r <= last_row; ++r) {
    auto& xs = crossings[static_cast<std::size_t>(r - first_row)];
    std::sort(xs.begin(), xs.end());
    const double y = static_cast<double>(r) * row_height;
    const double shift = (r & 1) ? spacing / 2 : 0.0;
    for (std::size_t k = 0; k + 1 < xs.size(); k += 2) {
      // Lattice columns x = j * spacing + shift strictly inside (xs[k], xs[k+1]).
      auto j = static_cast<std::int64_t>(std::floor((xs[k] - shift) / spacing)) + 1;
      for (double x = static_cast<double>(j) * spacing + shift; x < xs[k + 1];
           x = static_cast<double>(++j) * spacing + shift) {
        if (x <= xs[k]) continue;
        if (!to_ring.any_within({x, y}, clearance)) points.push_back({x, y});
      }
    }
  }
  return points;
}

}  // namespace orchid

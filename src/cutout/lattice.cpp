// Interior lattice for the cutout's level of detail (sculpture paper section 6.6).
#include "cutout/lattice.h"

#include <algorithm>
#include <cmath>
#include <cstdint>

#include "geometry/polyline.h"

namespace orchid {

double estimate_lattice_points(double area, double spacing) {
  return std::fabs(area) / (spacing * spacing * std::sqrt(3.0) / 2.0);
}

std::vector<Vec2> interior_lattice(const std::vector<Vec2>& ring, double spacing, double clearance) {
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

  // Bucket grid of edges for the clearance test; cells are at least `clearance` wide
  // so that the 3 x 3 cells around a point hold every edge that could be too near. It
  // is a dense grid over the ring's box, made coarser where the box would need more
  // than 4n cells (a long, thin, diagonal outline), which keeps it O(n) in memory.
  const double area_box = std::max(box.size().x * box.size().y, 1e-300);
  const double cell = std::max({clearance, spacing, std::sqrt(area_box / (4.0 * static_cast<double>(n)))});
  const auto columns = static_cast<std::int64_t>(std::floor(box.size().x / cell)) + 1;
  const auto rows = static_cast<std::int64_t>(std::floor(box.size().y / cell)) + 1;
  auto cell_of = [&](double v, double lo) { return static_cast<std::int64_t>(std::floor((v - lo) / cell)); };
  // Cell -> edges as one flat array (counting sort), to spare a map lookup per query.
  std::vector<std::uint32_t> start(static_cast<std::size_t>(columns * rows) + 1, 0);
  auto for_cells = [&](std::size_t i, auto&& visit) {
    const Vec2 a = ring[i], b = ring[(i + 1) % n];
    const auto x0 = std::max<std::int64_t>(0, cell_of(std::min(a.x, b.x), box.lo.x));
    const auto x1 = std::min<std::int64_t>(columns - 1, cell_of(std::max(a.x, b.x), box.lo.x));
    const auto y0 = std::max<std::int64_t>(0, cell_of(std::min(a.y, b.y), box.lo.y));
    const auto y1 = std::min<std::int64_t>(rows - 1, cell_of(std::max(a.y, b.y), box.lo.y));
    for (auto y = y0; y <= y1; ++y)
      for (auto x = x0; x <= x1; ++x) visit(static_cast<std::size_t>(y * columns + x));
  };
  for (std::size_t i = 0; i < n; ++i) for_cells(i, [&](std::size_t c) { ++start[c + 1]; });
  for (std::size_t c = 1; c < start.size(); ++c) start[c] += start[c - 1];
  std::vector<std::uint32_t> edges(start.back()), fill(start.begin(), start.end() - 1);
  for (std::size_t i = 0; i < n; ++i) for_cells(i, [&](std::size_t c) { edges[fill[c]++] = static_cast<std::uint32_t>(i); });
  auto clear = [&](Vec2 p) {
    const auto cx = cell_of(p.x, box.lo.x), cy = cell_of(p.y, box.lo.y);
    for (auto y = std::max<std::int64_t>(0, cy - 1); y <= std::min(rows - 1, cy + 1); ++y)
      for (auto x = std::max<std::int64_t>(0, cx - 1); x <= std::min(columns - 1, cx + 1); ++x) {
        const auto c = static_cast<std::size_t>(y * columns + x);
        for (std::uint32_t k = start[c]; k < start[c + 1]; ++k) {
          const std::uint32_t i = edges[k];
          if (distance_to_segment(p, ring[i], ring[(i + 1) % n]) < clearance) return false;
        }
      }
    return true;
  };

  for (auto r = first_row; r <= last_row; ++r) {
    auto& xs = crossings[static_cast<std::size_t>(r - first_row)];
    std::sort(xs.begin(), xs.end());
    const double y = static_cast<double>(r) * row_height;
    const double shift = (r & 1) ? spacing / 2 : 0.0;
    for (std::size_t k = 0; k + 1 < xs.size(); k += 2) {
      // Lattice columns x = j * spacing + shift strictly inside (xs[k], xs[k+1]).
      auto j = static_cast<std::int64_t>(std::floor((xs[k] - shift) / spacing)) + 1;
      for (double x = static_cast<double>(j) * spacing + shift; x < xs[k + 1]; x = static_cast<double>(++j) * spacing + shift) {
        if (x <= xs[k]) continue;
        if (clear({x, y})) points.push_back({x, y});
      }
    }
  }
  return points;
}

}  // namespace orchid

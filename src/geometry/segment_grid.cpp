// The uniform bucket grid of segments. See segment_grid.h for the contract.
#include "geometry/segment_grid.h"

#include <algorithm>
#include <cmath>

#include "geometry/polyline.h"

namespace orchid {
namespace {

// The grid's budgets, per segment: cells, and cells filed into.
constexpr double kCellsPerSegment = 4;
constexpr double kFilingPerSegment = 8;

// The cell of coordinate v along an axis of `cells` cells of side `side` from `lo`,
// the outermost for a coordinate beyond either end.
int cell_of(double v, double lo, double side, int cells) {
  const double c = std::floor((v - lo) / side);
  if (!(c > 0)) return 0;
  return c >= cells - 1 ? cells - 1 : static_cast<int>(c);
}

int cells_along(double extent, double side) { return static_cast<int>(std::floor(extent / side)) + 1; }

// How many cells filing every segment would take with cells of this side.
double filing_cost(const std::vector<Segment>& segments, Vec2 lo, double side, int nx, int ny) {
  double cost = 0;
  for (const Segment& s : segments) {
    const int i0 = cell_of(std::min(s.a.x, s.b.x), lo.x, side, nx),
              i1 = cell_of(std::max(s.a.x, s.b.x), lo.x, side, nx);
    const int j0 = cell_of(std::min(s.a.y, s.b.y), lo.y, side, ny),
              j1 = cell_of(std::max(s.a.y, s.b.y), lo.y, side, ny);
    cost += static_cast<double>(i1 - i0 + 1) * static_cast<double>(j1 - j0 + 1);
  }
  return cost;
}

}  // namespace

SegmentGrid::SegmentGrid(std::vector<Segment> segments, Box2 bounds, double cell) : segments_(std::move(segments)) {
  for (const Segment& s : segments_) bounds.add(s.a), bounds.add(s.b);
  if (bounds.empty()) bounds.add({0, 0});
  origin_ = bounds.lo;
  const Vec2 size = bounds.size();
  const double extent = std::max(size.x, size.y);
  const double count = static_cast<double>(std::max<std::size_t>(segments_.size(), 1));

  // The side: as asked (or one cell per segment), then no finer than 4 count cells
  // along the box, then doubled until within both budgets.
  if (!(cell > 0)) cell = std::sqrt(size.x * size.y / count);
  cell = std::max(cell, extent / (kCellsPerSegment * count));
  if (!(cell > 0)) cell = extent > 0 ? extent : 1;
  for (;;) {
    nx_ = cells_along(size.x, cell), ny_ = cells_along(size.y, cell);
    if (static_cast<double>(nx_) * ny_ <= kCellsPerSegment * count &&
        filing_cost(segments_, origin_, cell, nx_, ny_) <= kFilingPerSegment * count)
      break;
    cell *= 2;
  }
  cell_ = cell;

  // The cells' lists, packed (a counting sort): each cell's indices come out in order.
  start_.assign(static_cast<std::size_t>(nx_) * ny_ + 1, 0);
  auto for_cells = [&](const Segment& s, auto&& f) {
    const int i0 = column(std::min(s.a.x, s.b.x)), i1 = column(std::max(s.a.x, s.b.x));
    const int j0 = row(std::min(s.a.y, s.b.y)), j1 = row(std::max(s.a.y, s.b.y));
    for (int j = j0; j <= j1; ++j)
      for (int i = i0; i <= i1; ++i) f(index(i, j));
  };
  for (const Segment& s : segments_) for_cells(s, [&](std::size_t c) { ++start_[c + 1]; });
  for (std::size_t c = 1; c < start_.size(); ++c) start_[c] += start_[c - 1];
  items_.resize(start_.back());
  std::vector<std::uint32_t> fill(start_.begin(), start_.end() - 1);
  for (std::size_t k = 0; k < segments_.size(); ++k)
    for_cells(segments_[k], [&](std::size_t c) { items_[fill[c]++] = static_cast<std::uint32_t>(k); });
}

int SegmentGrid::column(double x) const { return cell_of(x, origin_.x, cell_, nx_); }
int SegmentGrid::row(double y) const { return cell_of(y, origin_.y, cell_, ny_); }

template <class Visit, class More>
void SegmentGrid::walk_rings(Vec2 p, Visit&& visit, More&& more) const {
  const int ci = column(p.x), cj = row(p.y);
  const int reach = std::max({ci, cj, nx_ - 1 - ci, ny_ - 1 - cj});
  // Whether visit asked to stop.
  auto at = [&](int i, int j) { return i >= 0 && j >= 0 && i < nx_ && j < ny_ && visit(cell(index(i, j))); };
  for (int k = 0; k <= reach; ++k) {
    if (k == 0) {
      if (at(ci, cj)) return;
    } else {
      for (int i = ci - k; i <= ci + k; ++i)
        if (at(i, cj - k) || at(i, cj + k)) return;
      for (int j = cj - k + 1; j <= cj + k - 1; ++j)
        if (at(ci - k, j) || at(ci + k, j)) return;
    }
    // A segment not seen yet lies only in rings k + 1 and beyond: k whole cells away.
    if (!more(k * cell_)) return;
  }
}

double SegmentGrid::distance(Vec2 p) const {
  if (segments_.empty()) return INFINITY;
  double best = INFINITY;
  walk_rings(
      p,
      [&](Cell c) {
        for (std::uint32_t k : c) best = std::min(best, distance_to_segment(p, segments_[k].a, segments_[k].b));
        return false;
      },
      [&](double unseen) { return best > unseen; });
  return best;
}

bool SegmentGrid::any_within(Vec2 p, double r) const {
  bool found = false;
  if (segments_.empty()) return found;
  walk_rings(
      p,
      [&](Cell c) {
        for (std::uint32_t k : c)
          if (distance_to_segment(p, segments_[k].a, segments_[k].b) < r) return found = true;
        return false;
      },
      [&](double unseen) { return unseen < r; });
  return found;
}

}  // namespace orchid

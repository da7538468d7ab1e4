// A uniform bucket grid of segments: the one spatial index of the program, shared by the
// column (distances to the chordal axis and to the ring), the cutout's lattice (clearance
// from the ring) and the search for an outline's self-crossing (pairs of edges near each
// other).
#pragma once

#include <cstddef>
#include <cstdint>
#include <vector>

#include "geometry/vec.h"

namespace orchid {

struct Segment {
  Vec2 a, b;  // a == b for a point
};

// Every segment is filed, by its index in the list given, in each cell its bounding box
// meets. Cells are squares over a box that holds every segment; a point outside that box
// is looked up from the border cell nearest it, and the answers stay exact.
class SegmentGrid {
 public:
  // The segments filed in one cell: indices into the list given, in increasing order.
  struct Cell {
    const std::uint32_t* first;
    const std::uint32_t* last;
    const std::uint32_t* begin() const { return first; }
    const std::uint32_t* end() const { return last; }
    std::size_t size() const { return static_cast<std::size_t>(last - first); }
  };

  // `bounds` is grown to hold every segment (give the box of the points that will be
  // asked about: queries are fastest inside it). `cell` is the side wanted for a cell; 0
  // (or anything not positive) asks for about one cell per segment. The grid makes the
  // cells coarser, doubling their side, until it has at most 4 cells per segment and
  // filing every segment costs at most 8 cells per segment on average: memory and
  // construction are O(segments) whatever their lengths and the box's shape.
  explicit SegmentGrid(std::vector<Segment> segments, Box2 bounds = {}, double cell = 0);

  double cell_side() const { return cell_; }

  // The distance from p to the nearest segment: exactly the smallest distance_to_segment
  // over all of them (whatever the grid's cells), or INFINITY when there is none. The
  // search walks square rings of cells outward from p's cell until no unseen segment can
  // be nearer: a few cells near the segments, at worst all of them.
  double distance(Vec2 p) const;

  // Whether some segment is nearer p than r (distance_to_segment < r): the same answer
  // as distance(p) < r, searching only the rings of cells within r, the 3 x 3 cells
  // about p when r is at most a cell's side, and stopping at the first segment found.
  bool any_within(Vec2 p, double r) const;

  // The cells in row-major order (rows from the box's bottom, each from its left), so
  // that a caller visiting every cell does so in the same order every time: a pair of
  // segments that share a point is filed together in at least one cell.
  std::size_t cell_count() const { return start_.size() - 1; }
  Cell cell(std::size_t c) const { return {items_.data() + start_[c], items_.data() + start_[c + 1]}; }

 private:
  int column(double x) const;
  int row(double y) const;
  std::size_t index(int i, int j) const { return static_cast<std::size_t>(j) * nx_ + i; }
  // Calls visit(cell) on the rings of cells about p's, nearest first, while
  // more(k) says that ring k + 1 could still hold something wanted.
  template <class Visit, class More>
  void walk_rings(Vec2 p, Visit&& visit, More&& more) const;

  std::vector<Segment> segments_;
  Vec2 origin_;
  double cell_ = 1;
  int nx_ = 1, ny_ = 1;
  std::vector<std::uint32_t> start_, items_;  // cell c holds items_[start_[c] .. start_[c + 1])
};

}  // namespace orchid

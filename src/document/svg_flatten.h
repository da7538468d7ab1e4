// Turns path segments in user space (lines, quadratic and cubic Béziers, elliptical
// arcs) into polylines in canvas units, adaptively, to a tolerance measured in canvas
// units, under a point budget that is checked as each point is produced.
#pragma once

#include <cstddef>
#include <vector>

#include "document/affine.h"
#include "document/svg_arc.h"
#include "document/svg_path.h"
#include "document/svg_syntax.h"
#include "geometry/vec.h"

namespace orchid {

class SvgFlattener {
 public:
  // Appends to `out`; reports a budget overrun or a coordinate past the doubles in `error`.
  SvgFlattener(const Affine& to_canvas, const SvgFlattenOptions& options, std::vector<SvgSubpath>& out,
               SvgSyntaxError& error);

  // Every call is in user space (a curve's `from` is the current point); `offset` is the command's within the attribute value.
  // Each returns false once `error` is set. A subpath of a moveto alone is dropped.
  bool move_to(Vec2 p, std::size_t offset);
  bool line_to(Vec2 p, std::size_t offset);
  bool quad_to(Vec2 from, Vec2 c, Vec2 p, std::size_t offset);
  bool cubic_to(Vec2 from, Vec2 c1, Vec2 c2, Vec2 p, std::size_t offset);
  bool arc_to(const SvgArcEndpoints& arc, std::size_t offset);
  // Z: the subpath is closed, its last point dropped when it is its first.
  void close();
  // Drops the last subpath when it holds a moveto alone, and checks the budget (which a
  // point that Z or a moveto may drop can pass for a moment); call after the last command.
  bool finish();

 private:
  bool add(Vec2 canvas_point, std::size_t offset);
  // A cubic's subdivision works about `origin` in units of `size`.
  struct CubicFrame {
    Vec2 origin;
    double size, tolerance2;  // the tolerance squared, in those units
    std::size_t offset;
  };
  bool cubic(const Vec2 (&p)[4], const CubicFrame& frame, int depth);
  void forget_lone_moveto();
  bool over_budget();

  Affine to_canvas_;
  double tolerance_;
  std::size_t max_points_;
  std::size_t points_ = 0;  // in `out_`, over all subpaths
  std::size_t overrun_offset_ = 0;  // the command of the point past the budget
  bool drawn_ = false;      // whether the last subpath has more than its moveto
  std::vector<SvgSubpath>& out_;
  SvgSyntaxError& error_;
};

}  // namespace orchid

// A three-stroke petal's axis and edges as uniform cubic B-splines sharing their knots,
// their control points found from the strokes so that the curves are the strokes drawn
// (orchid paper section 3.3): each stroke is read as the smooth curve through its drawn
// points, corners kept (surface/stroke_curve.h), sampled at equal fractions of that
// curve's length and interpolated there (surface/bspline_fit.h), with as many spans as
// its detail needs.
#pragma once

#include <cstddef>
#include <vector>

#include "base/budget.h"
#include "geometry/vec.h"

namespace orchid {

// How closely a petal follows its strokes, as a fraction of its width (the largest
// distance between its left and right strokes at the same fraction of their lengths):
// every drawn point of a stroke, and its smooth curve between them, lies within
// kPetalFitTolerance of its fitted curve's point at the same fraction, and within
// kPetalMeshTolerance of the mesh's row of edges through it, unless the spans or mesh rows reach their budgets (base/budget.h) or the strokes hold
// jitter or detail that more spans do not follow (fit_petal_rows).
inline constexpr double kPetalFitTolerance = 0.005;
inline constexpr double kPetalMeshTolerance = 0.01;

struct PetalRows {
  // Control points, one a row of the net from the base to the tip, with natural ends
  // (BSplineSurface::natural()): the curves start and end at their strokes' ends.
  std::vector<Vec2> axis, left, right;
  std::size_t mesh_rows = 0;  // the mesh's steps along the axis
  double width = 0;
  double error = 0;       // the largest distance of a stroke point from its curve's, at one fraction
  double mesh_error = 0;  // the same from the mesh's rows of edges
};

// The edge strokes are first extended straight to the axis's base and tip where they
// stop short of them ("extrapolated and clipped on the central axis"). Spans grow from 8
// by half until every stroke is within kPetalFitTolerance (at most budget::kPetalSpans);
// where more spans stop bringing the curves nearer (pen jitter, as the orchid paper
// section 3 says the B-spline itself smooths, or teeth finer than the budget), the fewest
// spans within 25% of the best error tried. The mesh rows grow from the larger of
// `min_mesh_rows` and the spans until it is within kPetalMeshTolerance, or within
// the fit's error plus kPetalFitTolerance (at most budget::kPetalMeshRows). Every
// stroke: at least 1 point. `most_spans` lowers the budget (surface/petal.cpp: where
// the sheet would turn over).
PetalRows fit_petal_rows(const std::vector<Vec2>& axis, const std::vector<Vec2>& left, const std::vector<Vec2>& right,
                         std::size_t min_mesh_rows, std::size_t most_spans = budget::kPetalSpans);

// The edge stroke joined to the axis's base and tip where it stops short of them, or
// its end moved onto the axis's where it is within 1% of the axis's chord of it.
std::vector<Vec2> joined_to_axis(std::vector<Vec2> edge, const std::vector<Vec2>& axis);

}  // namespace orchid

// Uniform cubic B-spline curves through given points: the control points that make a
// petal's edges and axis the strokes drawn (orchid paper section 3.3, "the control
// points" found from the strokes), in the form BSplineSurface::natural() extends a net.
#pragma once

#include <vector>

#include "geometry/vec.h"

namespace orchid {

// The control points Q[0..n-1] of the uniform cubic B-spline with natural ends (Q
// extended by 2 Q[0] - Q[1] and 2 Q[n-1] - Q[n-2], as BSplineSurface::natural() extends
// a net: no bending at either end) that passes through samples[k] at its k-th knot, the
// parameter k / (n - 1). Q[0] and Q[n-1] are the end samples; the others solve the
// tridiagonal system Q[k-1] + 4 Q[k] + Q[k+1] = 6 samples[k] (diagonally dominant, so
// solved by elimination without pivoting). `samples`: at least 2.
std::vector<Vec2> interpolating_control_points(const std::vector<Vec2>& samples);

// The point at parameter t (clamped to 0..1) of the uniform cubic B-spline of `control`
// (at least 2) with natural ends: the curve BSplineSurface::natural() makes of a row or
// column of its net.
Vec2 natural_bspline_point(const std::vector<Vec2>& control, double t);

}  // namespace orchid

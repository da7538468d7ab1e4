// A stroke read as a curve of its arc-length fraction: the orchid paper (section 3.3)
// matches a petal's three strokes at equal fractions of their lengths, so this is the
// curve its B-spline rows are fitted to (surface/petal_rows.h).
#pragma once

#include <vector>

#include "geometry/vec.h"

namespace orchid {

class StrokeCurve {
 public:
  // `points`: at least one; a stroke of no length stays at its first point.
  explicit StrokeCurve(std::vector<Vec2> points);

  // The point at fraction s (clamped to 0..1) of the length, found by bisection.
  Vec2 at(double s) const;
  double length() const { return cumulative_.back(); }
  const std::vector<Vec2>& points() const { return points_; }
  // The fraction of the length at each of its points, 0 first and 1 last (a stroke of
  // no length: all 0).
  std::vector<double> point_fractions() const;

 private:
  std::vector<Vec2> points_;
  std::vector<double> cumulative_;  // the length up to each point
};

}  // namespace orchid

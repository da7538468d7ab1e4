// A stroke read as a smooth curve through its drawn points, parameterised by its
// arc-length fraction: the orchid paper (section 3.3) matches a petal's three strokes at
// equal fractions of their lengths, and "the petal is the shape drawn", so the points a
// person drew are where the curve passes, smooth between them as a designer expects, and
// this is the curve its B-spline rows are fitted to (surface/petal_rows.h).
//
// Between drawn points the curve is the centripetal Catmull-Rom spline (Yuksel, Schaefer
// and Keyser 2011: no cusps or self-intersections within a segment, and little overshoot
// where the points are unevenly spaced). Where the stroke turns by more than
// kStrokeCornerDegrees at one point, or by more than kStrokeKinkDegrees between sides
// that turn less than a third of that at their other points (straight sides meeting
// at one point), that point is a corner drawn as a corner: the curve is split there and
// each side ends straight toward it. (The bundled samples' edges turn at most 55 degrees
// at a point, between neighbours turning more than a third of that: all smooth.) A segment's curve is flattened
// into steps of about 1/512 of the stroke's length (at most 64 a segment), so a densely
// drawn stroke (a tablet's points closer than that) stays its own polyline.
#pragma once

#include <vector>

#include "geometry/vec.h"

namespace orchid {

inline constexpr double kStrokeCornerDegrees = 60;
inline constexpr double kStrokeKinkDegrees = 45;

class StrokeCurve {
 public:
  // `points`: at least one; a stroke of no length stays at its first point. Repeated
  // points are one point of the curve.
  explicit StrokeCurve(std::vector<Vec2> points);

  // The point at fraction s (clamped to 0..1) of the curve's length, found by bisection.
  Vec2 at(double s) const;
  double length() const { return cumulative_.back(); }
  // The drawn points, as given.
  const std::vector<Vec2>& points() const { return points_; }
  // The fraction of the curve's length at each drawn point, 0 first and 1 last (a stroke
  // of no length: all 0).
  const std::vector<double>& point_fractions() const { return point_fractions_; }
  // The flattened curve, straight between its points: every drawn point is one of them.
  const std::vector<Vec2>& path() const { return path_; }
  // The fraction of the length at each point of path().
  std::vector<double> path_fractions() const;

 private:
  std::vector<Vec2> points_;
  std::vector<Vec2> path_;
  std::vector<double> cumulative_;  // the length along path_ up to each of its points
  std::vector<double> point_fractions_;
};

}  // namespace orchid

// Strokes as smooth curves through their drawn points, by arc-length fraction (orchid
// paper section 3.3, read as in surface/petal.cpp; the centripetal Catmull-Rom spline as
// in Yuksel, Schaefer and Keyser, "Parameterization and applications of Catmull-Rom
// curves", 2011, evaluated by the Barry-Goldman pyramid).
#include "surface/stroke_curve.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace orchid {
namespace {

constexpr double kStepsPerStroke = 512;
constexpr double kMostStepsPerSegment = 64;

// The stroke's turn at point i, in degrees (0 at its ends).
double turn(const std::vector<Vec2>& p, std::size_t i) {
  if (i == 0 || i + 1 >= p.size()) return 0;
  const Vec2 a = p[i] - p[i - 1], b = p[i + 1] - p[i];
  return std::atan2(std::abs(cross(a, b)), dot(a, b)) * 180 / M_PI;
}

// Whether interior point i is a corner: the stroke turns there by more than
// kStrokeCornerDegrees, or by more than kStrokeKinkDegrees while its neighbours turn less
// than a third of that (straight sides meeting at one point, as a corner drawn with
// three clicks).
bool is_corner(const std::vector<Vec2>& p, std::size_t i) {
  const double here = turn(p, i);
  return here > kStrokeCornerDegrees ||
         (here > kStrokeKinkDegrees && std::max(turn(p, i - 1), turn(p, i + 1)) < here / 3);
}

// The centripetal Catmull-Rom curve from p1 to p2 at f (0..1), p0 and p3 its neighbours.
Vec2 catmull_rom(Vec2 p0, Vec2 p1, Vec2 p2, Vec2 p3, double f) {
  const double t1 = std::sqrt(distance(p0, p1)), t2 = t1 + std::sqrt(distance(p1, p2)),
               t3 = t2 + std::sqrt(distance(p2, p3));
  const double t = t1 + f * (t2 - t1);
  auto mix = [](Vec2 a, Vec2 b, double ta, double tb, double x) { return lerp(a, b, (x - ta) / (tb - ta)); };
  const Vec2 a1 = mix(p0, p1, 0, t1, t), a2 = mix(p1, p2, t1, t2, t), a3 = mix(p2, p3, t2, t3, t);
  return mix(mix(a1, a2, 0, t2, t), mix(a2, a3, t1, t3, t), t1, t2, t);
}

// The drawn points without repeats.
std::vector<Vec2> distinct(const std::vector<Vec2>& points) {
  std::vector<Vec2> out{points.front()};
  for (Vec2 p : points)
    if (distance(p, out.back()) > 0) out.push_back(p);
  return out;
}

// The flattened curve through `p` (distinct points, at least 2): each piece between
// corners a Catmull-Rom spline, its ends' missing neighbours reflected (2 p0 - p1).
std::vector<Vec2> flattened(const std::vector<Vec2>& p) {
  double total = 0;
  for (std::size_t i = 1; i < p.size(); ++i) total += distance(p[i - 1], p[i]);
  const std::size_t n = p.size();
  std::vector<bool> breaks(n, false);
  breaks.front() = breaks.back() = true;
  for (std::size_t i = 1; i + 1 < n; ++i) breaks[i] = is_corner(p, i);
  std::vector<Vec2> out{p.front()};
  for (std::size_t i = 0; i + 1 < n; ++i) {
    const Vec2 before = breaks[i] ? p[i] * 2.0 - p[i + 1] : p[i - 1];
    const Vec2 after = breaks[i + 1] ? p[i + 1] * 2.0 - p[i] : p[i + 2];
    const double steps = std::clamp(std::ceil(kStepsPerStroke * distance(p[i], p[i + 1]) / total), 1.0, kMostStepsPerSegment);
    for (double k = 1; k < steps; ++k) out.push_back(catmull_rom(before, p[i], p[i + 1], after, k / steps));
    out.push_back(p[i + 1]);
  }
  return out;
}

}  // namespace

StrokeCurve::StrokeCurve(std::vector<Vec2> points) : points_(std::move(points)) {
  if (points_.empty()) throw std::invalid_argument("a stroke curve needs a point");
  const std::vector<Vec2> drawn = distinct(points_);
  path_ = drawn.size() < 2 ? drawn : flattened(drawn);
  cumulative_.reserve(path_.size());
  cumulative_.push_back(0);
  for (std::size_t i = 1; i < path_.size(); ++i) cumulative_.push_back(cumulative_.back() + distance(path_[i - 1], path_[i]));
  // Each drawn point's place on the path: the next path point at it, in order.
  const double total = length();
  point_fractions_.reserve(points_.size());
  std::size_t j = 0;
  for (Vec2 q : points_) {
    while (j + 1 < path_.size() && path_[j] != q) ++j;
    point_fractions_.push_back(total > 0 ? cumulative_[j] / total : 0);
  }
  if (total > 0) point_fractions_.back() = 1;
}

Vec2 StrokeCurve::at(double s) const {
  const double total = length();
  if (!(total > 0)) return path_.front();
  const double want = std::clamp(s, 0.0, 1.0) * total;
  // The first segment whose end is at or past `want`.
  const auto end = std::lower_bound(cumulative_.begin() + 1, cumulative_.end(), want);
  if (end == cumulative_.end()) return path_.back();
  const auto i = static_cast<std::size_t>(end - cumulative_.begin());
  const double from = cumulative_[i - 1], along = cumulative_[i] - from;
  return along > 0 ? lerp(path_[i - 1], path_[i], std::clamp((want - from) / along, 0.0, 1.0)) : path_[i];
}

std::vector<double> StrokeCurve::path_fractions() const {
  const double total = length();
  std::vector<double> out;
  out.reserve(cumulative_.size());
  for (double c : cumulative_) out.push_back(total > 0 ? c / total : 0);
  if (total > 0) out.back() = 1;
  return out;
}

}  // namespace orchid

// Strokes by arc-length fraction (orchid paper section 3.3, read as in surface/petal.cpp).
#include "surface/stroke_curve.h"

#include <algorithm>
#include <stdexcept>

namespace orchid {

StrokeCurve::StrokeCurve(std::vector<Vec2> points) : points_(std::move(points)) {
  if (points_.empty()) throw std::invalid_argument("a stroke curve needs a point");
  cumulative_.reserve(points_.size());
  cumulative_.push_back(0);
  for (std::size_t i = 1; i < points_.size(); ++i)
    cumulative_.push_back(cumulative_.back() + distance(points_[i - 1], points_[i]));
}

Vec2 StrokeCurve::at(double s) const {
  const double total = length();
  if (!(total > 0)) return points_.front();
  const double want = std::clamp(s, 0.0, 1.0) * total;
  // The first segment whose end is at or past `want`.
  const auto end = std::lower_bound(cumulative_.begin() + 1, cumulative_.end(), want);
  if (end == cumulative_.end()) return points_.back();
  const auto i = static_cast<std::size_t>(end - cumulative_.begin());
  const double from = cumulative_[i - 1], along = cumulative_[i] - from;
  return along > 0 ? lerp(points_[i - 1], points_[i], std::clamp((want - from) / along, 0.0, 1.0)) : points_[i];
}

std::vector<double> StrokeCurve::point_fractions() const {
  const double total = length();
  std::vector<double> out;
  out.reserve(cumulative_.size());
  for (double c : cumulative_) out.push_back(total > 0 ? c / total : 0);
  if (total > 0) out.back() = 1;
  return out;
}

}  // namespace orchid

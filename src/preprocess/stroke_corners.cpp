// Corners by turning angle over a window, sculpture paper section 6.3.
#include "preprocess/stroke_corners.h"

#include <algorithm>
#include <cmath>

namespace orchid {

double turn_over_window(const std::vector<Vec2>& ring, std::size_t i, std::size_t window) {
  const std::size_t n = ring.size();
  const Vec2 in = ring[i] - ring[(i + n - window % n) % n];
  const Vec2 out = ring[(i + window) % n] - ring[i];
  return std::atan2(std::fabs(cross(in, out)), dot(in, out));
}

std::vector<std::size_t> stroke_corners(const std::vector<Vec2>& ring, std::size_t window, double corner_degrees) {
  const std::size_t n = ring.size();
  std::vector<std::size_t> corners;
  if (window == 0 || 2 * window >= n) return corners;
  const double threshold = corner_degrees * M_PI / 180.0;
  std::vector<double> turn(n);
  std::size_t start = n;  // a point that is no corner, where the runs are cut
  for (std::size_t i = 0; i < n; ++i) {
    turn[i] = turn_over_window(ring, i, window);
    if (start == n && !(turn[i] > threshold)) start = i;
  }
  if (start == n) return corners;  // turning everywhere: no point stands out
  // Walk once round from `start`, keeping the sharpest point of each run over the threshold.
  std::size_t best = n;
  for (std::size_t k = 1; k <= n; ++k) {
    const std::size_t i = (start + k) % n;
    if (turn[i] > threshold) {
      if (best == n || turn[i] > turn[best]) best = i;
    } else if (best != n) {
      corners.push_back(best);
      best = n;
    }
  }
  std::sort(corners.begin(), corners.end());
  return corners;
}

}  // namespace orchid

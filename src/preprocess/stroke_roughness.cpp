// Roughness of a stroke by its turning, sculpture paper section 6.3.
#include "preprocess/stroke_roughness.h"

#include <algorithm>
#include <cmath>

namespace orchid {

double absolute_turning(const std::vector<Vec2>& ring) {
  const std::size_t n = ring.size();
  double sum = 0;
  for (std::size_t i = 0; i < n; ++i) {
    const Vec2 in = ring[i] - ring[(i + n - 1) % n], out = ring[(i + 1) % n] - ring[i];
    sum += std::atan2(std::fabs(cross(in, out)), dot(in, out));
  }
  return sum;
}

std::size_t turn_reversals(const std::vector<Vec2>& ring) {
  const std::size_t n = ring.size();
  std::size_t count = 0;
  double before = 0;
  for (std::size_t i = 0; i <= n && n >= 3; ++i) {
    const Vec2 p = ring[(i + n - 1) % n], q = ring[i % n], r = ring[(i + 1) % n];
    const double turn = cross(q - p, r - q);
    if (i > 0 && turn * before < 0) ++count;
    before = turn;
  }
  return count;
}

double roughness(const std::vector<Vec2>& drawn, const std::vector<Vec2>& smoothed) {
  const double after = absolute_turning(smoothed);
  return after > 0 ? absolute_turning(drawn) / after : 1.0;
}

namespace {

double median_of(std::vector<double>& values) {
  auto mid = values.begin() + static_cast<std::ptrdiff_t>(values.size() / 2);
  std::nth_element(values.begin(), mid, values.end());
  return *mid;
}

}  // namespace

double jitter_amplitude(const std::vector<Vec2>& ring, std::size_t k) {
  const std::size_t n = ring.size();
  k = std::max<std::size_t>(1, k);
  if (n < 2 * k + 1) return 0;
  std::vector<double> off;
  off.reserve(n);
  for (std::size_t i = 0; i < n; ++i) {
    const Vec2 a = ring[(i + n - k) % n], b = ring[(i + k) % n];
    const double chord = distance(a, b);
    if (chord > 0) off.push_back(cross(b - a, ring[i] - a) / chord);
  }
  if (off.empty()) return 0;
  const double middle = median_of(off);
  for (double& d : off) d = std::fabs(d - middle);
  // 1.4826 MADs make a standard deviation of a normal distribution; sqrt(1.5) offsets.
  return 1.4826 * median_of(off) / std::sqrt(1.5);
}

}  // namespace orchid

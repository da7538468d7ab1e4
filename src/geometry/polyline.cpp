// Ring measures and the stroke preprocessing of the sculpture paper, section 6.3.
#include "geometry/polyline.h"

#include <algorithm>
#include <cmath>
#include <utility>

namespace orchid {

double signed_area(const std::vector<Vec2>& ring) {
  // Shoelace about the first point, which keeps the sum well conditioned far from
  // the origin.
  if (ring.size() < 3) return 0;
  const Vec2 o = ring[0];
  double twice = 0;
  for (std::size_t i = 1; i + 1 < ring.size(); ++i) twice += cross(ring[i] - o, ring[i + 1] - o);
  return 0.5 * twice;
}

double perimeter(const std::vector<Vec2>& ring) {
  double sum = 0;
  for (std::size_t i = 0; i < ring.size(); ++i) sum += distance(ring[i], ring[(i + 1) % ring.size()]);
  return sum;
}

std::vector<std::size_t> remove_repeated_points(std::vector<Vec2>& ring) {
  std::vector<std::size_t> kept;
  std::vector<Vec2> out;
  for (std::size_t i = 0; i < ring.size(); ++i) {
    if (!out.empty() && ring[i] == out.back()) continue;
    out.push_back(ring[i]);
    kept.push_back(i);
  }
  while (out.size() > 1 && out.back() == out.front()) {
    out.pop_back();
    kept.pop_back();
  }
  ring = std::move(out);
  return kept;
}

double distance_to_segment(Vec2 p, Vec2 a, Vec2 b) {
  const Vec2 ab = b - a;
  const double len2 = dot(ab, ab);
  if (len2 == 0) return distance(p, a);
  const double t = std::clamp(dot(p - a, ab) / len2, 0.0, 1.0);
  return distance(p, a + ab * t);
}

namespace {

// Marks the points of the open chain ring[first..last] (indices modulo n) that
// Douglas-Peucker keeps, with an explicit stack instead of recursion.
void simplify_chain(const std::vector<Vec2>& ring, std::size_t first, std::size_t last,
                    double tolerance, std::vector<char>& keep) {
  const std::size_t n = ring.size();
  std::vector<std::pair<std::size_t, std::size_t>> stack{{first, last}};
  while (!stack.empty()) {
    auto [a, b] = stack.back();  // b > a, both unwrapped
    stack.pop_back();
    double worst = -1;
    std::size_t worst_i = a;
    for (std::size_t i = a + 1; i < b; ++i) {
      const double d = distance_to_segment(ring[i % n], ring[a % n], ring[b % n]);
      if (d > worst) {
        worst = d;
        worst_i = i;
      }
    }
    if (worst > tolerance) {
      keep[worst_i % n] = 1;
      stack.push_back({worst_i, b});
      stack.push_back({a, worst_i});
    }
  }
}

}  // namespace

std::vector<std::size_t> douglas_peucker_ring(const std::vector<Vec2>& ring, double tolerance) {
  const std::size_t n = ring.size();
  std::vector<std::size_t> kept;
  if (n < 4) {
    for (std::size_t i = 0; i < n; ++i) kept.push_back(i);
    return kept;
  }
  // A ring has no end points: anchor it at point 0 and the point farthest from it.
  std::size_t far = 1;
  for (std::size_t i = 2; i < n; ++i)
    if (distance(ring[i], ring[0]) > distance(ring[far], ring[0])) far = i;
  // Further anchors every kMaxChain points bound the cost: Douglas-Peucker is
  // O(n log n) on a drawn stroke but O(n^2) when each split peels off one point, and a
  // hostile 2e6-point outline must not hang. An extra kept point costs nothing here,
  // since the ring is resampled afterwards.
  constexpr std::size_t kMaxChain = 1024;
  std::vector<std::size_t> anchors{0};
  for (std::size_t i = kMaxChain; i < n; i += kMaxChain) {
    if (far > anchors.back() && far < i) anchors.push_back(far);
    anchors.push_back(i);
  }
  if (far > anchors.back()) anchors.push_back(far);
  anchors.push_back(n);  // point 0 again, unwrapped
  std::vector<char> keep(n, 0);
  for (std::size_t a = 0; a + 1 < anchors.size(); ++a) {
    keep[anchors[a] % n] = 1;
    simplify_chain(ring, anchors[a], anchors[a + 1], tolerance, keep);
  }
  for (std::size_t i = 0; i < n; ++i)
    if (keep[i]) kept.push_back(i);
  return kept;
}

std::vector<Vec2> resample_ring(const std::vector<Vec2>& ring, double spacing,
                                double corner_degrees) {
  const std::size_t n = ring.size();
  if (n < 3 || !(spacing > 0)) return ring;
  const double cos_corner = std::cos(corner_degrees * M_PI / 180.0);
  std::vector<std::size_t> corners;
  for (std::size_t i = 0; i < n; ++i) {
    const Vec2 in = ring[i] - ring[(i + n - 1) % n];
    const Vec2 out = ring[(i + 1) % n] - ring[i];
    if (dot(in, out) < cos_corner * length(in) * length(out)) corners.push_back(i);
  }
  return resample_ring_between(ring, spacing, std::move(corners));
}

std::vector<Vec2> resample_ring_between(const std::vector<Vec2>& ring, double spacing,
                                        std::vector<std::size_t> corners) {
  const std::size_t n = ring.size();
  if (n < 3 || !(spacing > 0)) return ring;
  if (corners.empty()) corners.push_back(0);

  std::vector<Vec2> out;
  // Each stretch runs from one corner to the next (the last wraps to the first).
  for (std::size_t c = 0; c < corners.size(); ++c) {
    const std::size_t begin = corners[c];
    std::size_t end = c + 1 < corners.size() ? corners[c + 1] : corners[0] + n;
    double len = 0;
    for (std::size_t i = begin; i < end; ++i) len += distance(ring[i % n], ring[(i + 1) % n]);
    const std::size_t pieces = std::max<std::size_t>(1, static_cast<std::size_t>(std::ceil(len / spacing - 1e-9)));
    const double step = len / static_cast<double>(pieces);
    out.push_back(ring[begin % n]);
    // Walk the stretch, emitting a point every `step` of arc length.
    std::size_t seg = begin;
    double seg_start = 0;  // arc length at ring[seg]
    for (std::size_t k = 1; k < pieces; ++k) {
      const double s = step * static_cast<double>(k);
      double seg_len = distance(ring[seg % n], ring[(seg + 1) % n]);
      while (seg_start + seg_len < s && seg + 1 < end) {
        seg_start += seg_len;
        ++seg;
        seg_len = distance(ring[seg % n], ring[(seg + 1) % n]);
      }
      const double t = seg_len > 0 ? std::clamp((s - seg_start) / seg_len, 0.0, 1.0) : 0.0;
      out.push_back(lerp(ring[seg % n], ring[(seg + 1) % n], t));
    }
  }
  return out;
}

Vec2 point_at_fraction(const std::vector<Vec2>& line, double s) {
  double total = 0;
  for (std::size_t i = 0; i + 1 < line.size(); ++i) total += distance(line[i], line[i + 1]);
  double want = std::clamp(s, 0.0, 1.0) * total;
  for (std::size_t i = 0; i + 1 < line.size(); ++i) {
    const double len = distance(line[i], line[i + 1]);
    if (want <= len || i + 2 == line.size()) return len > 0 ? lerp(line[i], line[i + 1], std::min(want / len, 1.0)) : line[i];
    want -= len;
  }
  return line.back();
}

bool point_in_ring(const std::vector<Vec2>& ring, Vec2 p) {
  bool inside = false;
  for (std::size_t i = 0, j = ring.size() - 1; i < ring.size(); j = i++) {
    const Vec2 a = ring[i], b = ring[j];
    if ((a.y > p.y) != (b.y > p.y) && p.x < a.x + (p.y - a.y) * (b.x - a.x) / (b.y - a.y)) inside = !inside;
  }
  return inside;
}

Vec2 nearest_point_on_ring(const std::vector<Vec2>& ring, Vec2 p) {
  Vec2 best = ring.empty() ? p : ring[0];
  double best_d = INFINITY;
  for (std::size_t i = 0; i < ring.size(); ++i) {
    const Vec2 a = ring[i], b = ring[(i + 1) % ring.size()];
    const Vec2 ab = b - a;
    const double len2 = dot(ab, ab);
    const double t = len2 > 0 ? std::clamp(dot(p - a, ab) / len2, 0.0, 1.0) : 0.0;
    const Vec2 q = a + ab * t;
    const double d = distance(p, q);
    if (d < best_d) {
      best_d = d;
      best = q;
    }
  }
  return best;
}

}  // namespace orchid

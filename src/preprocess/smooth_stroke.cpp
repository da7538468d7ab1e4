// Gaussian smoothing of a dense stroke by arc length with its corners pinned,
// sculpture paper section 6.3 ("evenly spaced and relatively smooth").
#include "preprocess/smooth_stroke.h"

#include <algorithm>
#include <cmath>

#include "geometry/polyline.h"
#include "preprocess/stroke_corners.h"
#include "preprocess/stroke_roughness.h"

namespace orchid {
namespace {

struct Samples {
  std::vector<Vec2> points;
  std::vector<std::size_t> source;
};

// The closed ring resampled `step` (about) apart by arc length, from its point 0.
Samples even_samples(const std::vector<Vec2>& ring, double step) {
  const std::size_t n = ring.size();
  const double total = perimeter(ring);
  const std::size_t count = std::max<std::size_t>(3, static_cast<std::size_t>(std::ceil(total / step)));
  const double h = total / static_cast<double>(count);
  Samples out;
  out.points.reserve(count);
  out.source.reserve(count);
  std::size_t seg = 0;
  double seg_start = 0, seg_len = distance(ring[0], ring[1 % n]);
  for (std::size_t k = 0; k < count; ++k) {
    const double s = h * static_cast<double>(k);
    while (seg_start + seg_len < s && seg + 1 < n) {
      seg_start += seg_len;
      ++seg;
      seg_len = distance(ring[seg], ring[(seg + 1) % n]);
    }
    const double t = seg_len > 0 ? std::clamp((s - seg_start) / seg_len, 0.0, 1.0) : 0.0;
    out.points.push_back(lerp(ring[seg], ring[(seg + 1) % n], t));
    out.source.push_back(seg);
  }
  return out;
}

// Three passes of a box filter of 2 r + 1 samples over `padded`, which carries 3 r
// extra samples at each end; returns the middle, the padding used up. Three boxes of
// width w make a near-Gaussian of sigma w / 2.
std::vector<Vec2> three_boxes(std::vector<Vec2> padded, std::size_t r) {
  for (int pass = 0; pass < 3; ++pass) {
    const std::size_t width = 2 * r + 1;
    std::vector<Vec2> next;
    next.reserve(padded.size() - 2 * r);
    Vec2 sum{0, 0};
    for (std::size_t i = 0; i < width; ++i) sum = sum + padded[i];
    for (std::size_t i = r;; ++i) {
      next.push_back(sum * (1.0 / static_cast<double>(width)));
      if (i + r + 1 >= padded.size()) break;
      sum = sum + padded[i + r + 1] - padded[i - r];
    }
    padded = std::move(next);
  }
  return padded;
}

// The closed ring smoothed as a loop (wrapped at its ends).
std::vector<Vec2> smooth_loop(const std::vector<Vec2>& ring, std::size_t r) {
  const std::size_t n = ring.size();
  r = std::min(r, (n - 1) / 6);
  if (r == 0) return ring;
  const std::size_t pad = 3 * r;
  std::vector<Vec2> padded;
  padded.reserve(n + 2 * pad);
  for (std::size_t i = 0; i < n + 2 * pad; ++i) padded.push_back(ring[(i + n - pad) % n]);
  return three_boxes(std::move(padded), r);
}

// An open run smoothed with its ends pinned: reflected through each end (a point s
// before the end mirrors the point s after it), so a straight run stays straight and
// the ends, odd-symmetric, stay where they are.
std::vector<Vec2> smooth_run(const std::vector<Vec2>& run, std::size_t r) {
  const std::size_t m = run.size();
  r = std::min(r, m > 1 ? (m - 1) / 3 : 0);
  if (r == 0) return run;
  const std::size_t pad = 3 * r;
  std::vector<Vec2> padded;
  padded.reserve(m + 2 * pad);
  for (std::size_t j = pad; j > 0; --j) padded.push_back(run[0] * 2.0 - run[j]);
  padded.insert(padded.end(), run.begin(), run.end());
  for (std::size_t j = 1; j <= pad; ++j) padded.push_back(run[m - 1] * 2.0 - run[m - 1 - j]);
  std::vector<Vec2> out = three_boxes(std::move(padded), r);
  out.front() = run.front();  // exact, not just up to rounding
  out.back() = run.back();
  return out;
}

double median_edge(const std::vector<Vec2>& ring) {
  std::vector<double> edges(ring.size());
  for (std::size_t i = 0; i < ring.size(); ++i) edges[i] = distance(ring[i], ring[(i + 1) % ring.size()]);
  auto mid = edges.begin() + static_cast<std::ptrdiff_t>(edges.size() / 2);
  std::nth_element(edges.begin(), mid, edges.end());
  return *mid;
}

// Where the corner at pre[i] (a smoothed ring, whose corners are rounded) was drawn: the
// meeting of the lines through its two sides, from `window` to half of it before and
// after; pre[i] itself when the sides are near parallel or meet far off.
Vec2 corner_apex(const std::vector<Vec2>& pre, std::size_t i, std::size_t window, double reach) {
  const std::size_t n = pre.size(), half = std::max<std::size_t>(1, window / 2);
  const Vec2 a1 = pre[(i + n - window) % n], a2 = pre[(i + n - half) % n];
  const Vec2 b1 = pre[(i + half) % n], b2 = pre[(i + window) % n];
  const Vec2 da = a2 - a1, db = b2 - b1;
  const double denom = cross(da, db);
  if (!(std::fabs(denom) > 1e-3 * length(da) * length(db))) return pre[i];
  const Vec2 apex = a1 + da * (cross(b1 - a1, db) / denom);
  return distance(apex, pre[i]) < reach ? apex : pre[i];
}

// One smoothing of the stroke by a Gaussian of `sigma` along its own (jittery) arc length.
SmoothedStroke smooth_at(const std::vector<Vec2>& ring, double sigma) {
  // Sample at a quarter sigma, or as densely as the stroke was drawn, so that no
  // drawn point is skipped over (the box filters cost O(1) a sample whatever their width).
  const double step = std::min(sigma / 4, perimeter(ring) / static_cast<double>(ring.size()));
  Samples even = even_samples(ring, step);
  const std::size_t n = even.points.size();
  const double h = perimeter(even.points) / static_cast<double>(n);
  const std::size_t r = std::max<std::size_t>(1, static_cast<std::size_t>(std::lround(sigma / h)));
  const std::size_t window = static_cast<std::size_t>(std::lround(3 * sigma / h));
  const std::vector<Vec2> pre = smooth_loop(even.points, r);
  const std::vector<std::size_t> corners = stroke_corners(pre, window);
  SmoothedStroke out;
  out.smoothed = true;
  if (corners.empty()) {
    out.ring = pre;
    out.source = std::move(even.source);
    return out;
  }
  for (std::size_t c = 0; c < corners.size(); ++c) {
    const std::size_t begin = corners[c];
    const std::size_t end = c + 1 < corners.size() ? corners[c + 1] : corners[0] + n;
    std::vector<Vec2> run;
    for (std::size_t i = begin; i <= end; ++i) run.push_back(even.points[i % n]);
    run.front() = corner_apex(pre, begin, window, sigma * 3);  // the jittery point drawn there is no better
    run.back() = corner_apex(pre, end % n, window, sigma * 3);
    const std::vector<Vec2> smoothed = smooth_run(run, r);
    out.corners.push_back(out.ring.size());
    for (std::size_t i = begin; i < end; ++i) {  // the run's last point is the next run's first
      out.ring.push_back(smoothed[i - begin]);
      out.source.push_back(even.source[i % n]);
    }
  }
  return out;
}

// The stroke smoothed at `sigma` along its meant length. Jitter lengthens the stroke
// several times over, and a sigma along its own length would cover only a few of its
// points: measure the stretch on the smoothed stroke and smooth again with sigma
// stretched to match, until it no longer grows much.
SmoothedStroke smooth_stretched(const std::vector<Vec2>& ring, double sigma) {
  const double drawn = perimeter(ring);
  const double widest = drawn / 64;  // a Gaussian wider than this would shrink the shape itself
  double stretch = 1;
  SmoothedStroke out = smooth_at(ring, std::min(sigma, widest));
  for (int pass = 0; pass < 4; ++pass) {
    const double next = drawn / perimeter(out.ring);
    if (!(next > 1.05 * stretch) || sigma * stretch >= widest) break;
    stretch = next;
    out = smooth_at(ring, std::min(sigma * stretch, widest));
  }
  return out;
}

}  // namespace

double smoothing_scale(double spacing) { return 0.75 * spacing; }

bool is_dense_stroke(const std::vector<Vec2>& ring, double spacing) {
  const std::size_t n = ring.size(), k = 4;
  if (n < 3) return false;
  const double edge = spacing / 2;
  if (median_edge(ring) < edge) return true;
  // Jitter lengthens every edge; over every 4th point it lengthens the stroke far less.
  if (n < 8 * k) return false;
  double coarse = 0;
  for (std::size_t i = 0; i < n; i += k) coarse += distance(ring[i], ring[std::min(i + k, n) % n]);
  return coarse / static_cast<double>(n) < edge;
}

SmoothedStroke as_drawn(const std::vector<Vec2>& ring) {
  SmoothedStroke out;
  out.ring = ring;
  for (std::size_t i = 0; i < ring.size(); ++i) out.source.push_back(i);
  return out;
}

double noise_scale(double amplitude, double step, double spacing) {
  // The residual jitter's curvature, amplitude * sqrt(step / sigma) / sigma^2 (a
  // Gaussian averages sigma / step points), at most 0.12 / spacing.
  return std::pow(amplitude * std::sqrt(step) * spacing / 0.12, 0.4);
}

SmoothedStroke smooth_stroke(const std::vector<Vec2>& ring, double spacing) {
  if (ring.size() < 3 || !(perimeter(ring) > 0)) return as_drawn(ring);
  const bool dense = is_dense_stroke(ring, spacing);
  // A stroke of few points that reverses its turn at fewer than a tenth of them is no
  // jitter: taken as drawn without the smoothing that roughness would need.
  if (!dense && 10 * turn_reversals(ring) < ring.size()) return as_drawn(ring);
  const double sigma = smoothing_scale(spacing);
  SmoothedStroke out = smooth_stretched(ring, sigma);
  if (!dense && roughness(ring, out.ring) < kRoughStroke) return as_drawn(ring);
  // Jitter of a larger amplitude, or drawn with fewer points, needs a wider Gaussian.
  const double step = perimeter(out.ring) / static_cast<double>(ring.size());
  const auto k = static_cast<std::size_t>(spacing / (2 * step));  // a chord of a spacing
  const double wanted = noise_scale(jitter_amplitude(ring, k), step, spacing);
  return wanted > sigma ? smooth_stretched(ring, wanted) : out;
}

}  // namespace orchid

// The fall-backs of the sculpture paper's section 6.3. See fallback_axes.h.
#include "cutout/fallback_axes.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <utility>

#include "geometry/polyline.h"
#include "geometry/ring_index.h"

namespace orchid {
namespace {

// An outline whose area is this share of its convex hull's has no concavity to fold
// about (section 6.3's second complication): it gets the default axis of Fig. 10 even
// where its resampled points made junctions that pruning then removed.
constexpr double kConvexEnough = 0.95;

// How many of the largest, most equilateral junctions the first complication tries.
// Jitter splits a round lobe (the mitten's palm) into more junctions before pruning
// than its clean outline: with 8, the thumb's own junction fell out of the list in 1
// stroke in 20, and only a chord of its tip was left to fold about.
constexpr std::size_t kJunctionsTried = 16;

// Two candidates' stretches of the ring that come within this many of its points of
// each other are one stretch. The ring is resampled at the outline's spacing, so this is
// two spacings: the mitten's palm and thumb meet at the notch, and jitter of a spacing
// moves the palm's chord a point off it.
constexpr std::uint32_t kTouchingSteps = 2;

// Area over convex hull area (Andrew's monotone chain).
double convexity(const std::vector<Vec2>& ring) {
  std::vector<Vec2> p = ring;
  std::sort(p.begin(), p.end(), [](Vec2 a, Vec2 b) { return a.x < b.x || (a.x == b.x && a.y < b.y); });
  std::vector<Vec2> hull(2 * p.size());
  std::size_t k = 0;
  for (std::size_t i = 0; i < p.size(); ++i) {
    while (k >= 2 && cross(hull[k - 1] - hull[k - 2], p[i] - hull[k - 2]) <= 0) --k;
    hull[k++] = p[i];
  }
  for (std::size_t i = p.size() - 1, t = k + 1; i-- > 0;) {
    while (k >= t && cross(hull[k - 1] - hull[k - 2], p[i] - hull[k - 2]) <= 0) --k;
    hull[k++] = p[i];
  }
  hull.resize(k > 1 ? k - 1 : k);
  const double h = signed_area(hull);
  return h > 0 ? signed_area(ring) / h : 1;
}

double triangle_area(const FlatMesh& m, const Triangle& t) {
  return 0.5 * cross(m.vertices[t[1]] - m.vertices[t[0]], m.vertices[t[2]] - m.vertices[t[0]]);
}

// The junctions before pruning, largest and most equilateral first (area times the
// quality 4 sqrt(3) area / sum of squared edges, 1 for an equilateral), at most
// kJunctionsTried of them.
std::vector<std::uint32_t> ranked_junctions(const TeddyTriangulation& teddy) {
  const FlatMesh& m = teddy.mesh;
  std::vector<std::pair<double, std::uint32_t>> ranked;
  for (std::uint32_t t = 0; t < m.triangles.size(); ++t) {
    if (teddy.classes[t] != TriangleClass::Junction) continue;
    const Triangle& tri = m.triangles[t];
    double squares = 0;
    for (int k = 0; k < 3; ++k) squares += std::pow(distance(m.vertices[tri[k]], m.vertices[tri[(k + 1) % 3]]), 2);
    const double area = triangle_area(m, tri);
    ranked.push_back({-area * 4 * std::sqrt(3.0) * area / squares, t});  // area x quality
  }
  std::sort(ranked.begin(), ranked.end());
  ranked.resize(std::min(ranked.size(), kJunctionsTried));
  std::vector<std::uint32_t> out;
  for (const auto& [rank, t] : ranked) out.push_back(t);
  return out;
}

// An edge a junction could fold about: how far its smaller side stands out, over the
// edge's length, and that side's stretch of the ring.
struct Candidate {
  double score;
  std::pair<std::uint32_t, std::uint32_t> edge;
  std::uint32_t s, e;  // the smaller side's ring interval
  std::uint32_t lobe_s = 0, lobe_e = 0;  // the widest candidate interval holding it (see lobes_of)
};

// The edges of `junctions` whose smaller side stands out beyond its semicircle, best
// first (equals in the order of the junctions and their edges).
std::vector<Candidate> candidates_of(const FlatMesh& m, const std::vector<std::uint32_t>& junctions) {
  const std::vector<Vec2>& ring = m.vertices;
  const std::size_t n = ring.size();
  std::vector<Candidate> candidates;
  for (std::uint32_t t : junctions)
    for (int k = 0; k < 3; ++k) {
      const auto [u, v] = triangle_edge(m, t, k);
      // The two sides are the ring from v round to u and from u round to v.
      const std::size_t left = ring_steps(v, u, n), right = ring_steps(u, v, n);
      const std::uint32_t s0 = left <= right ? v : u, e0 = left <= right ? u : v;
      const Vec2 a = ring[u], b = ring[v];
      const double len = distance(a, b);
      double depth = 0;
      for (std::uint32_t i = s0; i != e0; i = static_cast<std::uint32_t>((i + 1) % n))
        depth = std::max(depth, std::fabs(cross(b - a, ring[i] - a)) / len);
      if (depth / len > 0.5 * (1 + kSemicircleSlack)) candidates.push_back({depth / len, {u, v}, s0, e0});
    }
  std::stable_sort(candidates.begin(), candidates.end(),
                   [](const Candidate& x, const Candidate& y) { return x.score > y.score; });
  return candidates;
}

// Whether ring interval [s, e] holds [cs, ce].
bool holds(std::uint32_t s, std::uint32_t e, std::uint32_t cs, std::uint32_t ce, std::size_t n) {
  return in_ring_interval(cs, s, e, n) && in_ring_interval(ce, s, e, n) && ring_steps(s, cs, n) <= ring_steps(s, ce, n);
}

// Each candidate's lobe: the widest candidate interval that holds its own. Chords cut
// one lobe of the outline at different heights (the mitten's palm top, from its notch
// up), so it folds once, about the best of them.
void lobes_of(std::vector<Candidate>& candidates, std::size_t n) {
  for (Candidate& c : candidates) {
    c.lobe_s = c.s, c.lobe_e = c.e;
    for (const Candidate& p : candidates)
      if (holds(p.s, p.e, c.s, c.e, n) && ring_steps(p.s, p.e, n) > ring_steps(c.lobe_s, c.lobe_e, n))
        c.lobe_s = p.s, c.lobe_e = p.e;
  }
}

// Whether the lobes of c and k overlap, or come within kTouchingSteps of each other.
bool lobes_touch(const Candidate& c, const Candidate& k, std::size_t n) {
  const auto s = static_cast<std::uint32_t>((k.lobe_s + n - kTouchingSteps % n) % n);
  const auto e = static_cast<std::uint32_t>((k.lobe_e + kTouchingSteps) % n);
  return in_ring_interval(c.lobe_s, s, e, n) || in_ring_interval(c.lobe_e, s, e, n) ||
         in_ring_interval(s, c.lobe_s, c.lobe_e, n);
}

}  // namespace

void add_pre_pruning_junction_axes(const TeddyTriangulation& teddy, AxisList& axes) {
  const std::vector<Vec2>& ring = teddy.mesh.vertices;
  const std::size_t n = ring.size();
  const bool any_junction_before = std::count(teddy.classes.begin(), teddy.classes.end(), TriangleClass::Junction) > 0;
  if (!any_junction_before || !(convexity(ring) < kConvexEnough)) return;
  // One candidate is kept for each lobe of the ring, the best of it; of lobes that touch,
  // the smaller (an appendage folds onto the body it meets at their notch: the mitten's
  // thumb, not its palm's top, whichever of their chords jitter made the better).
  std::vector<Candidate> candidates = candidates_of(teddy.mesh, ranked_junctions(teddy));
  lobes_of(candidates, n);
  std::vector<std::size_t> order(candidates.size());
  for (std::size_t i = 0; i < order.size(); ++i) order[i] = i;
  const auto lobe_size = [&](std::size_t i) { return ring_steps(candidates[i].lobe_s, candidates[i].lobe_e, n); };
  std::stable_sort(order.begin(), order.end(), [&](std::size_t x, std::size_t y) { return lobe_size(x) < lobe_size(y); });
  std::vector<Candidate> kept;
  std::vector<char> keep(candidates.size(), 0);
  for (std::size_t i : order) {
    const Candidate& c = candidates[i];
    if (std::any_of(kept.begin(), kept.end(), [&](const Candidate& k) { return lobes_touch(c, k, n); })) continue;
    kept.push_back(c);
    keep[i] = 1;
  }
  for (std::size_t i = 0; i < candidates.size(); ++i)  // best first, as they stand out
    if (keep[i]) axes.add(FoldAxis::Kind::JunctionTerminal, candidates[i].edge);
}

Vec2 farthest_point(const std::vector<Vec2>& ring, Vec2 head) {
  Vec2 far = ring[0];
  for (Vec2 p : ring)
    if (distance(p, head) > distance(far, head)) far = p;
  return far;
}

FoldAxis default_axis(const std::vector<Vec2>& ring, Vec2 head) {
  const Vec2 far = farthest_point(ring, head);
  // A part drawn round the head is pinned there: folded in two across the pin, as a
  // sheet held at a point is, not about some edge point near it.
  const Vec2 q = point_in_ring(ring, head) ? head : nearest_point_on_ring(ring, head);
  Vec2 dir = far - head;
  if (length(dir) == 0) dir = {0, 1};
  dir = dir * (1 / length(dir));
  const Vec2 across{-dir.y, dir.x};
  // Drawn as far as the part reaches across, either side of q.
  double lo = 0, hi = 0;
  for (Vec2 p : ring) lo = std::min(lo, dot(p - q, across)), hi = std::max(hi, dot(p - q, across));
  FoldAxis axis;
  axis.kind = FoldAxis::Kind::Default;
  axis.from = q + across * lo, axis.to = q + across * hi;
  return axis;
}

}  // namespace orchid

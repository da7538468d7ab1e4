// Fold axes and foldable areas: Teddy's triangle classes (Igarashi et al. 1999; the
// sculpture paper's Fig. 8), Teddy-style pruning (section 6.2, Fig. 9), the two axis
// criteria of section 6.2 (Fig. 11 b, c), the complications of section 6.3, and the
// foldable areas of Fig. 11(e). Readings of the paper are marked "Reading:".
#include "cutout/fold_analysis.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <unordered_map>

#include "cgal/triangulate.h"
#include "geometry/polyline.h"

namespace orchid {

const char* axis_kind_name(FoldAxis::Kind kind) {
  switch (kind) {
    case FoldAxis::Kind::JunctionTerminal: return "junction-terminal";
    case FoldAxis::Kind::JunctionJunction: return "junction-junction";
    case FoldAxis::Kind::Narrowing: return "narrowing";
    case FoldAxis::Kind::Default: return "default";
    case FoldAxis::Kind::Crease: return "crease";
  }
  return "default";
}

namespace {

constexpr int kNone = -1;

// How far outside the semicircle a branch vertex may stand and still be pruned. A
// right-angled corner's vertex lies exactly on the circle over its diagonal (Thales),
// and resampled near-cocircular corners a hair either side of it: without this slack
// every corner of a rectangle would become a foldable area.
constexpr double kSemicircleSlack = 0.15;

// An outline whose area is this share of its convex hull's has no concavity to fold
// about (section 6.3's second complication): it gets the default axis of Fig. 10 even
// where its resampled points made junctions that pruning then removed.
constexpr double kConvexEnough = 0.95;

// Pruning passes at most (each removes whole branches; round lobes need a few).
constexpr int kMaxPruningRounds = 32;

// A neck needs the sheet to widen to this many times its width on both sides.
constexpr double kNeckRatio = 1.5;

struct Dual {
  // neighbour[t][k]: the triangle across edge k (t[k] -> t[k+1]), or kNone on the ring.
  std::vector<std::array<int, 3>> neighbour;
};

Dual build_dual(const FlatMesh& mesh) {
  Dual dual;
  dual.neighbour.assign(mesh.triangles.size(), {kNone, kNone, kNone});
  std::unordered_map<std::uint64_t, std::pair<int, int>> open;  // undirected edge -> (triangle, k)
  open.reserve(mesh.triangles.size() * 2);
  for (std::size_t t = 0; t < mesh.triangles.size(); ++t)
    for (int k = 0; k < 3; ++k) {
      const std::uint32_t u = mesh.triangles[t][k], v = mesh.triangles[t][(k + 1) % 3];
      const std::uint64_t key = std::uint64_t{std::min(u, v)} << 32 | std::max(u, v);
      auto [it, inserted] = open.try_emplace(key, static_cast<int>(t), k);
      if (!inserted) {
        dual.neighbour[t][k] = it->second.first;
        dual.neighbour[static_cast<std::size_t>(it->second.first)][it->second.second] = static_cast<int>(t);
      }
    }
  return dual;
}

TriangleClass class_of(int silhouette_edges) {
  return silhouette_edges >= 2 ? TriangleClass::Terminal
         : silhouette_edges == 1 ? TriangleClass::Sleeve
                                 : TriangleClass::Junction;
}

double triangle_area(const FlatMesh& m, const Triangle& t) {
  return 0.5 * cross(m.vertices[t[1]] - m.vertices[t[0]], m.vertices[t[2]] - m.vertices[t[0]]);
}

// The edge k of t as ring indices.
std::pair<std::uint32_t, std::uint32_t> edge(const FlatMesh& m, int t, int k) {
  const Triangle& tri = m.triangles[static_cast<std::size_t>(t)];
  return {tri[k], tri[(k + 1) % 3]};
}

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

// Is ring index i in the cyclic interval from s to e (counter-clockwise, inclusive)?
bool in_interval(std::uint32_t i, std::uint32_t s, std::uint32_t e, std::size_t n) {
  return (i + n - s) % n <= (e + n - s) % n;
}

// The stretch of the ring a branch cuts off, growing as the walk goes on, with its
// extreme points in 16 directions: the farthest of those from any centre is within 2%
// (cos 11.25 degrees) of the true farthest point, and the semicircle test's slack is
// 15%, so the test costs O(16) per edge instead of the branch's size.
class BranchRegion {
 public:
  explicit BranchRegion(const std::vector<Vec2>& ring) : ring_(ring) {
    for (int j = 0; j < kDirections; ++j)
      dirs_[j] = {std::cos(2 * M_PI * j / kDirections), std::sin(2 * M_PI * j / kDirections)};
    best_.fill(-std::numeric_limits<double>::infinity());
  }
  // Extends the region to the ring interval from s round to e (which holds the old one).
  void grow_to(std::uint32_t s, std::uint32_t e) {
    const std::size_t n = ring_.size();
    if (empty_) {
      for (std::uint32_t i = s;; i = static_cast<std::uint32_t>((i + 1) % n)) {
        add(i);
        if (i == e) break;
      }
      empty_ = false;
    } else {
      for (std::uint32_t i = s; i != s_; i = static_cast<std::uint32_t>((i + 1) % n)) add(i);
      for (std::uint32_t i = e_; i != e;) {
        i = static_cast<std::uint32_t>((i + 1) % n);
        add(i);
      }
    }
    s_ = s, e_ = e;
  }
  double farthest_from(Vec2 c) const {
    double d = 0;
    for (int j = 0; j < kDirections; ++j) d = std::max(d, distance(extreme_[j], c));
    return d;
  }

 private:
  static constexpr int kDirections = 16;
  void add(std::uint32_t i) {
    for (int j = 0; j < kDirections; ++j) {
      const double x = dot(ring_[i], dirs_[j]);
      if (x > best_[j]) best_[j] = x, extreme_[j] = ring_[i];
    }
  }
  const std::vector<Vec2>& ring_;
  std::array<Vec2, kDirections> dirs_, extreme_;
  std::array<double, kDirections> best_;
  std::uint32_t s_ = 0, e_ = 0;
  bool empty_ = true;
};

}  // namespace

FoldAnalysis analyze_folds(const std::vector<Vec2>& ring, Vec2 head) {
  FoldAnalysis out;
  out.mesh = triangulate_ring(ring);
  const FlatMesh& m = out.mesh;
  const std::size_t n = ring.size(), count = m.triangles.size();
  const Dual dual = build_dual(m);

  // Classes before pruning: silhouette edges are the ring's.
  out.classes.resize(count);
  for (std::size_t t = 0; t < count; ++t)
    out.classes[t] = class_of(static_cast<int>(std::count(dual.neighbour[t].begin(), dual.neighbour[t].end(), kNone)));

  // Pruning (section 6.2, Fig. 9): from each terminal, walk the (unbranching) chain to
  // the first junction; the branch is too small to fold if it fits the semicircle on the
  // junction's edge. Reading: "the total area of the traversed triangles fits within a
  // semi circle" is Teddy's test, every vertex of the branch inside that circle; the
  // branch is everything the edge cuts off, so its vertices are the stretch of the ring
  // on the branch's side.
  //
  // Beyond the paper's single pass: where the outline's points are nearly cocircular (a
  // round lobe, resampled), the first pass leaves a coarse polygon of junction triangles
  // over chords of the lobe, and every chord would become an axis. Pruning is repeated
  // on the reclassified triangles, as Teddy merges branches, until nothing more fits.
  out.pruned.assign(count, 0);
  auto kept_neighbour = [&](int t, int k) {
    const int nb = dual.neighbour[static_cast<std::size_t>(t)][k];
    return nb != kNone && !out.pruned[static_cast<std::size_t>(nb)] ? nb : kNone;
  };
  out.reclassified = out.classes;
  auto reclassify = [&] {
    for (std::size_t t = 0; t < count; ++t) {
      if (out.pruned[t]) continue;
      int silhouette = 0;
      for (int k = 0; k < 3; ++k) silhouette += kept_neighbour(static_cast<int>(t), k) == kNone;
      out.reclassified[t] = class_of(silhouette);
    }
  };
  for (int round = 0; round < kMaxPruningRounds; ++round) {
    bool changed = false;
    for (std::size_t start = 0; start < count; ++start) {
      if (out.pruned[start] || out.reclassified[start] != TriangleClass::Terminal) continue;
      std::vector<int> branch{static_cast<int>(start)};
      BranchRegion region(ring);
      int prev = kNone, cur = static_cast<int>(start);
      bool prune = false;
      for (;;) {
        int next = kNone, next_k = kNone;
        for (int k = 0; k < 3; ++k) {
          const int nb = kept_neighbour(cur, k);
          if (nb != kNone && nb != prev) next = nb, next_k = k;
        }
        if (next == kNone || out.reclassified[static_cast<std::size_t>(next)] == TriangleClass::Terminal) break;
        // The edge u -> v that `cur` leaves by has the branch on its left: the ring from
        // v round to u. Teddy tests the semicircle at every edge of the walk: once the
        // branch outgrows one, it is a part of its own and the walk stops.
        const auto [u, v] = edge(m, cur, next_k);
        region.grow_to(v, u);
        const Vec2 centre = (ring[u] + ring[v]) * 0.5;
        if (region.farthest_from(centre) > 0.5 * distance(ring[u], ring[v]) * (1 + kSemicircleSlack)) break;
        if (out.reclassified[static_cast<std::size_t>(next)] == TriangleClass::Junction) {
          prune = true;
          break;
        }
        branch.push_back(next);
        prev = cur, cur = next;
      }
      if (!prune) continue;
      for (int t : branch) out.pruned[static_cast<std::size_t>(t)] = 1;
      changed = true;
    }
    if (!changed) break;
    reclassify();
  }
  bool any_junction_before = false, any_junction_after = false;
  for (std::size_t t = 0; t < count; ++t) {
    any_junction_before |= out.classes[t] == TriangleClass::Junction;
    any_junction_after |= !out.pruned[t] && out.reclassified[t] == TriangleClass::Junction;
  }

  // Axes whose ends are both within two ring edges of another's are the same fold (a
  // tie in a corridor of even width): the first one found is kept.
  double mean_edge = 0;
  for (std::size_t i = 0; i < n; ++i) mean_edge += distance(ring[i], ring[(i + 1) % n]) / static_cast<double>(n);
  auto add_axis = [&](FoldAxis::Kind kind, std::pair<std::uint32_t, std::uint32_t> e) {
    const Vec2 p = ring[e.first], q = ring[e.second];
    const double near = 2.5 * mean_edge;
    for (const FoldAxis& a : out.axes)
      if ((distance(a.from, p) < near && distance(a.to, q) < near) || (distance(a.from, q) < near && distance(a.to, p) < near))
        return;
    FoldAxis axis;
    axis.kind = kind;
    axis.a = e.first, axis.b = e.second;
    axis.from = ring[e.first], axis.to = ring[e.second];
    out.axes.push_back(axis);
  };

  // Chains of the kept triangles: from each junction (or, with none, from a terminal)
  // through sleeves to a terminal or the next junction. The edges crossed along the way
  // measure the sheet's width.
  struct Chain {
    int begin, end;                       // triangles at either end
    std::vector<std::pair<std::uint32_t, std::uint32_t>> edges;
  };
  std::vector<Chain> chains;
  auto walk = [&](int from, int k) {
    Chain c{from, kNone, {edge(m, from, k)}};
    int prev = from, cur = kept_neighbour(from, k);
    while (out.reclassified[static_cast<std::size_t>(cur)] == TriangleClass::Sleeve) {
      int next = kNone, next_k = kNone;
      for (int j = 0; j < 3; ++j) {
        const int nb = kept_neighbour(cur, j);
        if (nb != kNone && nb != prev) next = nb, next_k = j;
      }
      if (next == kNone) break;
      c.edges.push_back(edge(m, cur, next_k));
      prev = cur, cur = next;
    }
    c.end = cur;
    return c;
  };
  for (std::size_t t = 0; t < count; ++t) {
    if (out.pruned[t]) continue;
    const bool junction = out.reclassified[t] == TriangleClass::Junction;
    const bool lone_terminal = !any_junction_after && out.reclassified[t] == TriangleClass::Terminal;
    if (!junction && !lone_terminal) continue;
    for (int k = 0; k < 3; ++k) {
      if (kept_neighbour(static_cast<int>(t), k) == kNone) continue;
      Chain c = walk(static_cast<int>(t), k);
      if (junction && out.reclassified[static_cast<std::size_t>(c.end)] == TriangleClass::Terminal) {
        add_axis(FoldAxis::Kind::JunctionTerminal, c.edges.front());  // Fig. 11(b)
      } else if (junction && static_cast<std::size_t>(c.end) > t && c.edges.size() > 1) {
        // Only across a corridor: two junctions that touch share an edge in the middle
        // of one body, not a place where the paper would fold.
        // Fig. 11(c): the shortest non-silhouette edge between the two junctions (found
        // from both ends; kept once).
        auto shortest = *std::min_element(c.edges.begin(), c.edges.end(), [&](const auto& x, const auto& y) {
          return distance(ring[x.first], ring[x.second]) < distance(ring[y.first], ring[y.second]);
        });
        add_axis(FoldAxis::Kind::JunctionJunction, shortest);
      } else if (!junction && static_cast<std::size_t>(c.end) < t) {
        continue;  // the same lone chain, walked from its other end
      }
      chains.push_back(std::move(c));
    }
  }

  // Beyond the paper (its section 6.3 leaves S and U shapes, peanuts and hourglasses
  // without an axis): along every chain, a width that is a local minimum, with the sheet
  // at least kNeckRatio times wider somewhere on both sides, is a neck; in each basin
  // between two wide places only the narrowest counts.
  for (const Chain& c : chains) {
    std::vector<double> w;
    for (const auto& e : c.edges) w.push_back(distance(ring[e.first], ring[e.second]));
    // Running maxima from either end, and the widest place since the last neck, keep
    // this O(chain length).
    std::vector<double> before(w.size()), after(w.size());
    for (std::size_t i = 0; i < w.size(); ++i) before[i] = std::max(w[i], i ? before[i - 1] : 0.0);
    for (std::size_t i = w.size(); i-- > 0;) after[i] = std::max(w[i], i + 1 < w.size() ? after[i + 1] : 0.0);
    std::vector<std::size_t> necks;
    double since_neck = 0;  // the widest width after the last neck
    for (std::size_t i = 1; i + 1 < w.size(); ++i) {
      since_neck = std::max(since_neck, w[i]);
      if (w[i] > w[i - 1] || w[i] > w[i + 1]) continue;
      if (std::min(before[i - 1], after[i + 1]) < kNeckRatio * w[i]) continue;
      if (!necks.empty()) {
        const std::size_t j = necks.back();
        if (since_neck < kNeckRatio * std::max(w[i], w[j])) {  // the same basin: keep the narrower
          if (w[i] < w[j]) necks.back() = i, since_neck = w[i];
          continue;
        }
      }
      necks.push_back(i);
      since_neck = w[i];
    }
    for (std::size_t i : necks) add_axis(FoldAxis::Kind::Narrowing, c.edges[i]);
  }

  // Section 6.3, first complication: pruning removed every junction, though the outline
  // has concavities. "There is usually at least one pre-pruning junction triangle that is
  // larger and shaped closer to an equilateral. The shortest edge of this triangle is the
  // significant fold axis." Reading, and beyond it: the shortest edge can cut off a
  // corner that pruning rightly removed (the mitten's), so among the edges of the eight
  // largest, most equilateral junctions those chosen are the edges whose smaller side
  // stands out farthest beyond its semicircle; none that stands out means no axis here.
  if (out.axes.empty() && any_junction_before && convexity(ring) < kConvexEnough) {
    std::vector<std::pair<double, int>> ranked;
    for (std::size_t t = 0; t < count; ++t) {
      if (out.classes[t] != TriangleClass::Junction) continue;
      const Triangle& tri = m.triangles[t];
      double squares = 0;
      for (int k = 0; k < 3; ++k) squares += std::pow(distance(m.vertices[tri[k]], m.vertices[tri[(k + 1) % 3]]), 2);
      const double area = triangle_area(m, tri);
      ranked.push_back({-area * 4 * std::sqrt(3.0) * area / squares, static_cast<int>(t)});  // area x quality
    }
    std::sort(ranked.begin(), ranked.end());
    ranked.resize(std::min<std::size_t>(ranked.size(), 8));
    // Every edge whose smaller side stands out beyond its semicircle is a candidate; the
    // best are kept, one for each stretch of the ring (a U gets one axis for each arm).
    struct Candidate {
      double score;
      std::pair<std::uint32_t, std::uint32_t> edge;
      std::uint32_t s, e;  // the smaller side's ring interval
    };
    std::vector<Candidate> candidates;
    for (const auto& [rank, t] : ranked)
      for (int k = 0; k < 3; ++k) {
        const auto [u, v] = edge(m, t, k);
        // The two sides are the ring from v round to u and from u round to v.
        const std::size_t left = (u + n - v) % n, right = (v + n - u) % n;
        const std::uint32_t s0 = left <= right ? v : u, e0 = left <= right ? u : v;
        const Vec2 a = ring[u], b = ring[v];
        const double len = distance(a, b);
        double depth = 0;
        for (std::uint32_t i = s0; i != e0; i = static_cast<std::uint32_t>((i + 1) % n))
          depth = std::max(depth, std::fabs(cross(b - a, ring[i] - a)) / len);
        if (depth / len > 0.5 * (1 + kSemicircleSlack)) candidates.push_back({depth / len, {u, v}, s0, e0});
      }
    std::stable_sort(candidates.begin(), candidates.end(), [](const Candidate& x, const Candidate& y) { return x.score > y.score; });
    std::vector<Candidate> kept;
    for (const Candidate& c : candidates) {
      const bool overlaps = std::any_of(kept.begin(), kept.end(), [&](const Candidate& k) {
        return in_interval(c.s, k.s, k.e, n) || in_interval(c.e, k.s, k.e, n) || in_interval(k.s, c.s, c.e, n);
      });
      if (overlaps) continue;
      kept.push_back(c);
      add_axis(FoldAxis::Kind::JunctionTerminal, c.edge);
    }
  }

  // Section 6.3, second complication, and Fig. 10: no axis at all. Reading: "the line
  // orthogonal to the vector that extends from the origin to the point on the surface
  // that is furthest from the origin", the origin being the flower head; it is drawn
  // through the outline's point nearest the head, where the part is anchored.
  if (out.axes.empty()) {
    Vec2 far = ring[0];
    for (Vec2 p : ring)
      if (distance(p, head) > distance(far, head)) far = p;
    const Vec2 q = nearest_point_on_ring(ring, head);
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
    out.axes.push_back(axis);
    FoldableArea whole;
    whole.axis = 0;
    whole.whole = true;
    whole.triangles = count;
    whole.area = signed_area(ring);
    out.areas.push_back(std::move(whole));
    return out;
  }

  // Foldable areas (Fig. 11 e): each axis divides the sheet in two, "using the original
  // (non-pruned) set of triangles". A side is the stretch of the ring from one end of
  // the axis round to the other; its area comes from prefix sums of the shoelace terms,
  // and a polygon of k corners triangulates into k - 2 triangles, so each area is O(1).
  std::vector<double> shoelace(n + 1, 0.0);  // shoelace[i]: sum of cross(r_j, r_j+1) for j < i
  for (std::size_t i = 0; i < n; ++i) shoelace[i + 1] = shoelace[i] + cross(ring[i], ring[(i + 1) % n]);
  auto side_area = [&](std::uint32_t s0, std::uint32_t e0) {
    // Edges s0 -> ... -> e0 along the ring, then the chord e0 -> s0.
    double twice = e0 >= s0 ? shoelace[e0] - shoelace[s0] : (shoelace[n] - shoelace[s0]) + shoelace[e0];
    twice += cross(ring[e0], ring[s0]);
    return 0.5 * twice;
  };
  struct Side {
    std::uint32_t s, e;  // the ring interval
  };
  std::vector<Side> sides;
  for (std::size_t ai = 0; ai < out.axes.size(); ++ai) {
    const FoldAxis& axis = out.axes[ai];
    for (const Side side : {Side{axis.a, axis.b}, Side{axis.b, axis.a}}) {
      FoldableArea area;
      area.axis = static_cast<int>(ai);
      area.ring_begin = side.s, area.ring_end = side.e;
      area.area = side_area(side.s, side.e);
      area.triangles = (side.e + n - side.s) % n + 1 - 2;
      out.areas.push_back(std::move(area));
      sides.push_back(side);
    }
  }
  // Nesting: the parent is the smallest area whose stretch of the ring holds this one's.
  for (std::size_t i = 0; i < out.areas.size(); ++i) {
    double best = std::numeric_limits<double>::infinity();
    for (std::size_t j = 0; j < out.areas.size(); ++j) {
      if (i == j || out.areas[j].area <= out.areas[i].area) continue;
      if (in_interval(sides[i].s, sides[j].s, sides[j].e, n) && in_interval(sides[i].e, sides[j].s, sides[j].e, n) &&
          (sides[i].s + n - sides[j].s) % n <= (sides[i].e + n - sides[j].s) % n && out.areas[j].area < best) {
        best = out.areas[j].area;
        out.areas[i].parent = static_cast<int>(j);
      }
    }
  }
  return out;
}

std::vector<Vec2> area_perimeter(const FoldAnalysis& analysis, const FoldableArea& area) {
  if (!area.polygon.empty()) return area.polygon;
  const std::vector<Vec2>& ring = analysis.mesh.vertices;
  if (area.whole) return ring;
  std::vector<Vec2> out;
  for (std::uint32_t i = area.ring_begin;; i = static_cast<std::uint32_t>((i + 1) % ring.size())) {
    out.push_back(ring[i]);
    if (i == area.ring_end) break;
  }
  return out;
}

bool area_holds_ring_vertex(const FoldableArea& area, std::uint32_t i, std::size_t n) {
  return area.whole || in_interval(i, area.ring_begin, area.ring_end, n);
}

int pick_area(const FoldAnalysis& analysis, Vec2 p) {
  // The boundary-only triangle under p (on an edge, either); an area holds it when its
  // stretch of the ring holds all three corners.
  const FlatMesh& m = analysis.mesh;
  int under = -1;
  for (std::size_t t = 0; t < m.triangles.size() && under < 0; ++t) {
    const Vec2 a = m.vertices[m.triangles[t][0]], b = m.vertices[m.triangles[t][1]], c = m.vertices[m.triangles[t][2]];
    if (cross(b - a, p - a) >= 0 && cross(c - b, p - b) >= 0 && cross(a - c, p - c) >= 0) under = static_cast<int>(t);
  }
  if (under < 0) return -1;
  const Triangle& tri = m.triangles[static_cast<std::size_t>(under)];
  int best = -1;
  for (std::size_t i = 0; i < analysis.areas.size(); ++i) {
    const FoldableArea& a = analysis.areas[i];
    if (!a.polygon.empty()) continue;  // a crease's pieces are lifted by their crease, not picked
    const bool holds = area_holds_ring_vertex(a, tri[0], m.vertices.size()) &&
                       area_holds_ring_vertex(a, tri[1], m.vertices.size()) &&
                       area_holds_ring_vertex(a, tri[2], m.vertices.size());
    if (holds && a.area > 0 && (best < 0 || a.area < analysis.areas[static_cast<std::size_t>(best)].area))
      best = static_cast<int>(i);
  }
  return best;
}

}  // namespace orchid

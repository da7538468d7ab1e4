// Teddy's triangle classes (Igarashi et al. 1999; the sculpture paper's Fig. 8) and
// Teddy-style pruning (section 6.2, Fig. 9). Readings of the paper are marked "Reading:".
#include "cutout/teddy_pruning.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <optional>
#include <utility>

#include "cgal/triangulate.h"

namespace orchid {
namespace {

// Pruning passes at most (each removes whole branches; round lobes need a few).
constexpr int kMaxPruningRounds = 32;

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

// The branch from terminal `start`: its triangles when it is small enough to prune, the
// walk having reached a junction with every edge crossed inside its semicircle.
//
// Reading: "the total area of the traversed triangles fits within a semi circle" is
// Teddy's test, every vertex of the branch inside that circle; the branch is everything
// the edge cuts off, so its vertices are the stretch of the ring on the branch's side.
std::optional<std::vector<std::uint32_t>> prunable_branch(const TeddyTriangulation& teddy, const TriangleDual& dual,
                                                          std::uint32_t start) {
  const std::vector<Vec2>& ring = teddy.mesh.vertices;
  std::vector<std::uint32_t> branch{start};
  BranchRegion region(ring);
  std::uint32_t prev = kNone, cur = start;
  for (;;) {
    const std::optional<DualStep> step = step_from(dual, teddy.pruned, cur, prev);
    if (!step || teddy.reclassified[step->to] == TriangleClass::Terminal) return std::nullopt;
    // The edge u -> v that `cur` leaves by has the branch on its left: the ring from
    // v round to u. Teddy tests the semicircle at every edge of the walk: once the
    // branch outgrows one, it is a part of its own and the walk stops.
    const auto [u, v] = triangle_edge(teddy.mesh, cur, step->edge);
    region.grow_to(v, u);
    const Vec2 centre = (ring[u] + ring[v]) * 0.5;
    if (region.farthest_from(centre) > 0.5 * distance(ring[u], ring[v]) * (1 + kSemicircleSlack)) return std::nullopt;
    if (teddy.reclassified[step->to] == TriangleClass::Junction) return branch;
    branch.push_back(step->to);
    prev = cur, cur = step->to;
  }
}

// One round of pruning over the terminals of the last classes, in triangle order (a
// branch pruned early in the round is already gone for the walks after it). Returns
// whether anything was pruned.
bool prune_round(TeddyTriangulation& teddy, const TriangleDual& dual) {
  bool changed = false;
  for (std::uint32_t start = 0; start < teddy.mesh.triangles.size(); ++start) {
    if (teddy.pruned[start] || teddy.reclassified[start] != TriangleClass::Terminal) continue;
    const auto branch = prunable_branch(teddy, dual, start);
    if (!branch) continue;
    for (std::uint32_t t : *branch) teddy.pruned[t] = 1;
    changed = true;
  }
  return changed;
}

}  // namespace

TriangleClass class_of(int silhouette_edges) {
  return silhouette_edges >= 2   ? TriangleClass::Terminal
         : silhouette_edges == 1 ? TriangleClass::Sleeve
                                 : TriangleClass::Junction;
}

TeddyTriangulation teddy_triangulation(FlatMesh mesh, const TriangleDual& dual) {
  TeddyTriangulation teddy;
  teddy.mesh = std::move(mesh);
  const auto count = static_cast<std::uint32_t>(teddy.mesh.triangles.size());
  // Classes before pruning: silhouette edges are the ring's.
  teddy.classes.resize(count);
  for (std::uint32_t t = 0; t < count; ++t) teddy.classes[t] = class_of(silhouette_edges(dual, {}, t));

  // Beyond the paper's single pass: where the outline's points are nearly cocircular (a
  // round lobe, resampled), the first pass leaves a coarse polygon of junction triangles
  // over chords of the lobe, and every chord would become an axis. Pruning is repeated
  // on the reclassified triangles, as Teddy merges branches, until nothing more fits.
  teddy.pruned.assign(count, 0);
  teddy.reclassified = teddy.classes;
  for (int round = 0; round < kMaxPruningRounds && prune_round(teddy, dual); ++round)
    for (std::uint32_t t = 0; t < count; ++t)
      if (!teddy.pruned[t]) teddy.reclassified[t] = class_of(silhouette_edges(dual, teddy.pruned, t));
  return teddy;
}

TeddyTriangulation teddy_triangulation(const std::vector<Vec2>& ring) {
  FlatMesh mesh = triangulate_ring(ring);
  const TriangleDual dual = triangle_dual(mesh);
  return teddy_triangulation(std::move(mesh), dual);
}

}  // namespace orchid

// Fold axes along the chains (sculpture paper section 6.2, Fig. 11 b, c) and necks,
// beyond the paper. See fold_axes.h.
#include "cutout/fold_axes.h"

#include <algorithm>

namespace orchid {
namespace {

// A neck needs the sheet to widen to this many times its width on both sides.
constexpr double kNeckRatio = 1.5;

// The positions along a chain's widths `w` of its necks (see add_neck_axes).
std::vector<std::size_t> necks_of(const std::vector<double>& w) {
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
  return necks;
}

}  // namespace

const char* axis_kind_name(FoldAxis::Kind kind) {
  switch (kind) {
    case FoldAxis::Kind::JunctionTerminal:
      return "junction-terminal";
    case FoldAxis::Kind::JunctionJunction:
      return "junction-junction";
    case FoldAxis::Kind::Narrowing:
      return "narrowing";
    case FoldAxis::Kind::Default:
      return "default";
    case FoldAxis::Kind::Crease:
      return "crease";
  }
  return "default";
}

AxisList::AxisList(const std::vector<Vec2>& ring) : ring_(ring) {
  const std::size_t n = ring.size();
  for (std::size_t i = 0; i < n; ++i) mean_edge_ += distance(ring[i], ring[(i + 1) % n]) / static_cast<double>(n);
}

void AxisList::add(FoldAxis::Kind kind, std::pair<std::uint32_t, std::uint32_t> edge) {
  const Vec2 p = ring_[edge.first], q = ring_[edge.second];
  const double near = 2.5 * mean_edge_;
  for (const FoldAxis& a : axes_)
    if ((distance(a.from, p) < near && distance(a.to, q) < near) ||
        (distance(a.from, q) < near && distance(a.to, p) < near))
      return;
  FoldAxis axis;
  axis.kind = kind;
  axis.a = edge.first, axis.b = edge.second;
  axis.from = p, axis.to = q;
  axes_.push_back(axis);
}

void add_junction_axes(const TeddyTriangulation& teddy, const std::vector<FoldChain>& chains, AxisList& axes) {
  const std::vector<Vec2>& ring = teddy.mesh.vertices;
  for (const FoldChain& c : chains) {
    if (teddy.reclassified[c.begin] != TriangleClass::Junction) continue;
    if (teddy.reclassified[c.end] == TriangleClass::Terminal) {
      axes.add(FoldAxis::Kind::JunctionTerminal, c.edges.front());  // Fig. 11(b)
    } else if (c.end > c.begin && c.edges.size() > 1) {
      // Only across a corridor: two junctions that touch share an edge in the middle
      // of one body, not a place where the paper would fold.
      // Fig. 11(c): the shortest non-silhouette edge between the two junctions (found
      // from both ends; kept once).
      auto shortest = *std::min_element(c.edges.begin(), c.edges.end(), [&](const auto& x, const auto& y) {
        return distance(ring[x.first], ring[x.second]) < distance(ring[y.first], ring[y.second]);
      });
      axes.add(FoldAxis::Kind::JunctionJunction, shortest);
    }
  }
}

void add_neck_axes(const std::vector<Vec2>& ring, const std::vector<FoldChain>& chains, AxisList& axes) {
  for (const FoldChain& c : chains) {
    std::vector<double> w;
    for (const auto& e : c.edges) w.push_back(distance(ring[e.first], ring[e.second]));
    for (std::size_t i : necks_of(w)) axes.add(FoldAxis::Kind::Narrowing, c.edges[i]);
  }
}

}  // namespace orchid

// Foldable areas (sculpture paper Fig. 11 e). See foldable_areas.h.
#include "cutout/foldable_areas.h"

#include <algorithm>
#include <cmath>
#include <tuple>
#include <utility>

#include "geometry/polyline.h"
#include "geometry/ring_index.h"

namespace orchid {
namespace {

// The nesting: each area's parent is the smallest larger area whose stretch of the ring
// holds its own (on equal areas the first). Candidates are tried smallest first, so the
// search stops at the first that holds it: near linear for the many nested areas of a
// long strip, where trying every pair made a sliver's analysis quadratic (issue 10).
void link_parents(std::vector<FoldableArea>& areas, std::size_t n) {
  std::vector<std::size_t> by_area(areas.size());
  for (std::size_t i = 0; i < by_area.size(); ++i) by_area[i] = i;
  std::stable_sort(by_area.begin(), by_area.end(),
                   [&](std::size_t a, std::size_t b) { return areas[a].area < areas[b].area; });
  for (std::size_t i = 0; i < areas.size(); ++i) {
    const FoldableArea& inner = areas[i];
    // The first candidate larger than inner: all before it are no larger.
    auto first = std::upper_bound(by_area.begin(), by_area.end(), inner.area,
                                  [&](double a, std::size_t j) { return a < areas[j].area; });
    for (auto it = first; it != by_area.end(); ++it) {
      const FoldableArea& outer = areas[*it];
      if (in_ring_interval(inner.ring_begin, outer.ring_begin, outer.ring_end, n) &&
          in_ring_interval(inner.ring_end, outer.ring_begin, outer.ring_end, n) &&
          ring_steps(outer.ring_begin, inner.ring_begin, n) <= ring_steps(outer.ring_begin, inner.ring_end, n)) {
        areas[i].parent = static_cast<int>(*it);
        break;
      }
    }
  }
}

// The ring clipped to the points p of positive height(p) (Sutherland-Hodgman against one
// half-plane): where the line crosses the outline more than twice, the pieces come out
// joined by stretches of the line itself, which enclose nothing, so the shoelace area and
// an even-odd test off the line are the pieces'.
template <class Height>
std::vector<Vec2> clipped(const std::vector<Vec2>& ring, Height height) {
  std::vector<Vec2> out;
  auto put = [&](Vec2 p) {
    if (out.empty() || !(out.back() == p)) out.push_back(p);
  };
  for (std::size_t i = 0; i < ring.size(); ++i) {
    const Vec2 p = ring[i], q = ring[(i + 1) % ring.size()];
    const double hp = height(p), hq = height(q);
    if (hp > 0) put(p);
    if ((hp > 0) != (hq > 0)) put(p + (q - p) * (hp / (hp - hq)));  // a vertex on the line is its own crossing
  }
  if (out.size() > 1 && out.front() == out.back()) out.pop_back();
  return out;
}

// The shortest stretch of a ring holding every vertex flagged in `beyond` (some are, some
// are not): from just after the longest run of unflagged vertices round to just before it.
std::pair<std::uint32_t, std::uint32_t> stretch_holding(const std::vector<char>& beyond) {
  const std::size_t n = beyond.size();
  std::size_t start = 0;
  while (!beyond[start]) ++start;
  std::size_t best_begin = 0, best_length = 0;
  for (std::size_t k = 0; k < n;) {
    const std::size_t i = (start + k) % n;
    if (beyond[i]) {
      ++k;
      continue;
    }
    std::size_t length = 0;
    while (k + length < n && !beyond[(start + k + length) % n]) ++length;
    if (length > best_length) best_begin = i, best_length = length;
    k += length;
  }
  return {static_cast<std::uint32_t>((best_begin + best_length) % n),
          static_cast<std::uint32_t>((best_begin + n - 1) % n)};
}

}  // namespace

std::vector<FoldableArea> foldable_areas(const std::vector<Vec2>& ring, const std::vector<FoldAxis>& axes) {
  // Each axis divides the sheet in two. A side is the stretch of the ring from one end of
  // the axis round to the other; its area comes from prefix sums of the shoelace terms,
  // and a polygon of k corners triangulates into k - 2 triangles, so each area is O(1).
  const std::size_t n = ring.size();
  std::vector<double> shoelace(n + 1, 0.0);  // shoelace[i]: sum of cross(r_j, r_j+1) for j < i
  for (std::size_t i = 0; i < n; ++i) shoelace[i + 1] = shoelace[i] + cross(ring[i], ring[(i + 1) % n]);
  auto side_area = [&](std::uint32_t s0, std::uint32_t e0) {
    // Edges s0 -> ... -> e0 along the ring, then the chord e0 -> s0.
    double twice = e0 >= s0 ? shoelace[e0] - shoelace[s0] : (shoelace[n] - shoelace[s0]) + shoelace[e0];
    twice += cross(ring[e0], ring[s0]);
    return 0.5 * twice;
  };
  std::vector<FoldableArea> areas;
  for (std::size_t ai = 0; ai < axes.size(); ++ai) {
    const FoldAxis& axis = axes[ai];
    for (const auto& [s, e] : {std::pair{axis.a, axis.b}, std::pair{axis.b, axis.a}}) {
      FoldableArea area;
      area.axis = static_cast<int>(ai);
      area.ring_begin = s, area.ring_end = e;
      area.area = side_area(s, e);
      area.triangles = ring_steps(s, e, n) + 1 - 2;
      areas.push_back(std::move(area));
    }
  }
  link_parents(areas, n);
  return areas;
}

FoldableArea whole_part(const FlatMesh& mesh) {
  FoldableArea whole;
  whole.axis = 0;
  whole.whole = true;
  whole.triangles = mesh.triangles.size();
  whole.area = signed_area(mesh.vertices);
  return whole;
}

FoldableArea default_area(const FlatMesh& mesh, const FoldAxis& axis, Vec2 toward) {
  const std::vector<Vec2>& ring = mesh.vertices;
  const Vec2 along = axis.to - axis.from;
  // Heights are cross products with the axis, its length times the distance from its
  // line; within a thousand millionth of the axis's length is on the line.
  const double on_line = 1e-9 * dot(along, along);
  const double t = cross(along, toward - axis.from);
  if (!(std::fabs(t) > on_line)) return whole_part(mesh);
  const int side = t > 0 ? 1 : -1;
  // Within on_line of the line is on it (a ring vertex there stays, and is its own crossing).
  auto height = [&](Vec2 p) {
    const double h = side * cross(along, p - axis.from);
    return std::fabs(h) <= on_line ? 0.0 : h;
  };
  std::vector<char> beyond(ring.size());
  bool short_of_it = false;
  for (std::size_t i = 0; i < ring.size(); ++i) {
    beyond[i] = height(ring[i]) > 0;
    short_of_it = short_of_it || height(ring[i]) < 0;
  }
  // A part reaching across the line nowhere (its anchor on the line, the rest beyond it)
  // turns as a whole.
  if (!short_of_it) return whole_part(mesh);
  FoldableArea area;
  area.axis = 0;
  area.side = side;
  area.polygon = clipped(ring, height);
  area.area = signed_area(area.polygon);
  std::tie(area.ring_begin, area.ring_end) = stretch_holding(beyond);
  for (const Triangle& tri : mesh.triangles)  // those the fold moves, wholly or in part
    if (beyond[tri[0]] || beyond[tri[1]] || beyond[tri[2]]) ++area.triangles;
  return area;
}

bool area_holds_ring_vertex(const FoldableArea& area, std::uint32_t i, std::size_t n) {
  return area.whole || in_ring_interval(i, area.ring_begin, area.ring_end, n);
}

std::vector<Vec2> area_perimeter(const std::vector<Vec2>& ring, const FoldableArea& area) {
  if (!area.polygon.empty()) return area.polygon;
  if (area.whole) return ring;
  std::vector<Vec2> out;
  for (std::uint32_t i = area.ring_begin;; i = static_cast<std::uint32_t>((i + 1) % ring.size())) {
    out.push_back(ring[i]);
    if (i == area.ring_end) break;
  }
  return out;
}

std::optional<std::size_t> pick_area(const FlatMesh& m, const std::vector<FoldableArea>& areas, Vec2 p) {
  // The boundary-only triangle under p (on an edge, either); an area holds it when its
  // stretch of the ring holds all three corners.
  const Triangle* under = nullptr;
  for (const Triangle& t : m.triangles) {
    const Vec2 a = m.vertices[t[0]], b = m.vertices[t[1]], c = m.vertices[t[2]];
    if (cross(b - a, p - a) >= 0 && cross(c - b, p - b) >= 0 && cross(a - c, p - c) >= 0) {
      under = &t;
      break;
    }
  }
  if (!under) return std::nullopt;
  const Triangle& tri = *under;
  std::optional<std::size_t> best;
  for (std::size_t i = 0; i < areas.size(); ++i) {
    const FoldableArea& a = areas[i];
    if (!a.polygon.empty() && a.side == 0) continue;  // a crease's pieces are lifted by their crease, not picked
    // The default axis's side is no stretch of the ring's triangles: the line crosses them.
    const bool holds = a.side != 0 ? point_in_ring(a.polygon, p)
                                   : area_holds_ring_vertex(a, tri[0], m.vertices.size()) &&
                                         area_holds_ring_vertex(a, tri[1], m.vertices.size()) &&
                                         area_holds_ring_vertex(a, tri[2], m.vertices.size());
    if (holds && a.area > 0 && (!best || a.area < areas[*best].area)) best = i;
  }
  return best;
}

}  // namespace orchid

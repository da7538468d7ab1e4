#include "compare/mesh_compare.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <iterator>
#include <map>
#include <tuple>
#include <unordered_map>
#include <utility>

namespace orchid {
namespace {

// How many of B's free vertices near a vertex of A are looked at, at most: only a
// cluster of more vertices within the tolerance of one another than this meets it.
constexpr std::size_t kMaxCandidates = 256;

// A triangle rotated to start at its lexicographically smallest corner, so that
// rotations compare equal and the winding is kept.
Triangle canonical_by_position(Triangle t, const std::vector<Vec3>& p) {
  auto less = [&](std::uint32_t i, std::uint32_t j) {
    return std::tie(p[i].x, p[i].y, p[i].z) < std::tie(p[j].x, p[j].y, p[j].z);
  };
  std::rotate(t.begin(), std::min_element(t.begin(), t.end(), less), t.end());
  return t;
}

// B's vertices hashed by cell of the tolerance's size: a match of a point is within the
// tolerance, so in one of the 27 cells round it. A vertex that is taken leaves its cell.
class VertexGrid {
 public:
  VertexGrid(const std::vector<Vec3>& points, double tolerance)
      : points_(points), tolerance_(tolerance), cell_(std::max(tolerance, 1e-300)) {
    for (std::uint32_t i = 0; i < points.size(); ++i) {
      const Vec3 p = points[i];
      cells_[key(cell_of(p.x), cell_of(p.y), cell_of(p.z))].push_back(i);
    }
  }

  // The nearest free vertex within the tolerance of `p`, taken out of the grid, and its
  // distance; UINT32_MAX if there is none. The search stops at an exact match or after
  // kMaxCandidates, so that a cloud of a million coincident vertices (issue 10) is
  // matched in linear time.
  std::pair<std::uint32_t, double> take_nearest(const Vec3& p) {
    double best = INFINITY;
    std::vector<std::uint32_t>* best_cell = nullptr;
    std::size_t best_k = 0, seen = 0;
    const auto cx = cell_of(p.x), cy = cell_of(p.y), cz = cell_of(p.z);
    for (auto x = cx - 1; x <= cx + 1 && best > 0 && seen < kMaxCandidates; ++x)
      for (auto y = cy - 1; y <= cy + 1 && best > 0 && seen < kMaxCandidates; ++y)
        for (auto z = cz - 1; z <= cz + 1 && best > 0 && seen < kMaxCandidates; ++z) {
          auto it = cells_.find(key(x, y, z));
          if (it == cells_.end()) continue;
          std::vector<std::uint32_t>& list = it->second;
          for (std::size_t k = 0; k < list.size() && best > 0 && seen < kMaxCandidates; ++k, ++seen) {
            const double d = length(points_[list[k]] - p);
            if (d <= tolerance_ && d < best) best = d, best_cell = &list, best_k = k;
          }
        }
    if (!best_cell) return {UINT32_MAX, best};
    const std::uint32_t j = (*best_cell)[best_k];
    (*best_cell)[best_k] = best_cell->back();  // taken: out of the grid
    best_cell->pop_back();
    return {j, best};
  }

 private:
  static std::uint64_t key(std::int64_t x, std::int64_t y, std::int64_t z) {
    return static_cast<std::uint64_t>(x) * 73856093u ^ static_cast<std::uint64_t>(y) * 19349663u ^
           static_cast<std::uint64_t>(z) * 83492791u;
  }
  // Clamped (and NaN sent to cell 0), so that a vertex at 1e300 or NaN from a hostile
  // glTF is neither an overflowing conversion nor a cell whose neighbour overflows.
  std::int64_t cell_of(double v) const {
    const double c = std::floor(v / cell_);
    constexpr double kFar = 4e18;  // below 2^62, so cell +- 1 fits an int64
    constexpr std::int64_t kFarCell = 4'000'000'000'000'000'000;
    return c > -kFar && c < kFar ? static_cast<std::int64_t>(c) : c >= kFar ? kFarCell : c <= -kFar ? -kFarCell : 0;
  }

  const std::vector<Vec3>& points_;
  double tolerance_, cell_;
  std::unordered_map<std::uint64_t, std::vector<std::uint32_t>> cells_;
};

// Each vertex of A matched to a distinct vertex of B within the tolerance; false (with
// the difference said) when some have none.
bool match_vertices(const NamedMesh& a, const NamedMesh& b, double tolerance, std::vector<std::uint32_t>& match,
                    MeshComparison& out) {
  VertexGrid grid(b.positions, tolerance);
  match.assign(a.positions.size(), UINT32_MAX);
  std::size_t unmatched = 0;
  double worst_unmatched = 0;
  // The nearest-distance search for an unmatched vertex reads all of B: bounded in all.
  const std::size_t searched = std::max<std::size_t>(1, std::min<std::size_t>(1000, 100000000 / (b.positions.size() + 1)));
  for (std::uint32_t i = 0; i < a.positions.size(); ++i) {
    const auto [j, d] = grid.take_nearest(a.positions[i]);
    if (j != UINT32_MAX) {
      match[i] = j;
      out.max_deviation = std::max(out.max_deviation, d);
    } else if (unmatched++ < searched) {  // how far off is it? bounded, so a large, very different mesh stays cheap
      double nearest = INFINITY;
      for (const Vec3& q : b.positions) nearest = std::min(nearest, length(q - a.positions[i]));
      worst_unmatched = std::max(worst_unmatched, nearest);
    }
  }
  if (unmatched == 0) return true;
  out.differences.push_back({a.name, std::to_string(unmatched) + " of " + std::to_string(a.positions.size()) +
                                         " vertices have no match within " + message_number(tolerance) +
                                         " (the farthest is " + message_number(worst_unmatched) + " from any vertex of B)"});
  out.max_deviation = std::max(out.max_deviation, worst_unmatched);
  return false;
}

// How many of A's triangles, carried to B by `match`, B does not have. Triangles are
// compared as the positions of B's vertices they join, so that coincident vertices (a
// seam) matched the other way round still make the same triangles.
std::size_t missing_triangles(const NamedMesh& a, const NamedMesh& b, const std::vector<std::uint32_t>& match) {
  using Corners = std::array<std::array<double, 3>, 3>;
  auto corners = [&](Triangle t) {
    t = canonical_by_position(t, b.positions);
    Corners c;
    for (int k = 0; k < 3; ++k) c[k] = {b.positions[t[k]].x, b.positions[t[k]].y, b.positions[t[k]].z};
    return c;
  };
  std::vector<Corners> mapped, theirs;
  mapped.reserve(a.triangles.size());
  theirs.reserve(b.triangles.size());
  for (const Triangle& t : a.triangles) mapped.push_back(corners({match[t[0]], match[t[1]], match[t[2]]}));
  for (const Triangle& t : b.triangles) theirs.push_back(corners(t));
  std::sort(mapped.begin(), mapped.end());
  std::sort(theirs.begin(), theirs.end());
  std::vector<Corners> missing;
  std::set_difference(mapped.begin(), mapped.end(), theirs.begin(), theirs.end(), std::back_inserter(missing));
  return missing.size();
}

void compare_pair(const NamedMesh& a, const NamedMesh& b, double tolerance, MeshComparison& out) {
  auto differ = [&](std::string what) { out.differences.push_back({a.name, std::move(what)}); };
  if (a.positions.size() != b.positions.size()) {
    differ(std::to_string(a.positions.size()) + " vertices against " + std::to_string(b.positions.size()));
    return;
  }
  if (a.triangles.size() != b.triangles.size()) {
    differ(std::to_string(a.triangles.size()) + " triangles against " + std::to_string(b.triangles.size()));
    return;
  }
  std::vector<std::uint32_t> match;
  if (!match_vertices(a, b, tolerance, match, out)) return;
  if (const std::size_t missing = missing_triangles(a, b, match))
    differ(std::to_string(missing) + " of " + std::to_string(a.triangles.size()) +
           " triangles join other vertices (or wind the other way)");
}

}  // namespace

MeshComparison compare_meshes(const std::vector<NamedMesh>& a, const std::vector<NamedMesh>& b, double tolerance) {
  MeshComparison out;
  // Meshes of one name are paired in the order they come (names may repeat).
  std::map<std::string, std::vector<const NamedMesh*>> by_name;
  for (const NamedMesh& m : b) by_name[m.name].push_back(&m);
  std::map<std::string, std::size_t> used;
  for (const NamedMesh& m : a) {
    ++out.meshes;
    out.vertices += m.positions.size();
    out.triangles += m.triangles.size();
    auto it = by_name.find(m.name);
    std::size_t& k = used[m.name];
    if (it == by_name.end() || k >= it->second.size()) {
      out.differences.push_back({m.name, "only in A"});
      continue;
    }
    compare_pair(m, *it->second[k++], tolerance, out);
  }
  for (const auto& [name, meshes] : by_name)
    for (std::size_t k = used.count(name) ? used[name] : 0; k < meshes.size(); ++k)
      out.differences.push_back({name, "only in B"});
  return out;
}

}  // namespace orchid

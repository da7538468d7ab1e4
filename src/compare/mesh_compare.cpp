#include "compare/mesh_compare.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <map>
#include <tuple>
#include <unordered_map>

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
  // Hash B's vertices by cell; a match is within tolerance, so in one of 27 cells.
  const double cell = std::max(tolerance, 1e-300);
  auto key = [&](std::int64_t x, std::int64_t y, std::int64_t z) {
    return static_cast<std::uint64_t>(x) * 73856093u ^ static_cast<std::uint64_t>(y) * 19349663u ^
           static_cast<std::uint64_t>(z) * 83492791u;
  };
  // Clamped (and NaN sent to cell 0), so that a vertex at 1e300 or NaN from a hostile
  // glTF is neither an overflowing conversion nor a cell whose neighbour overflows.
  auto cell_of = [&](double v) {
    const double c = std::floor(v / cell);
    constexpr double kFar = 4e18;  // below 2^62, so cell +- 1 fits an int64
    return c > -kFar && c < kFar ? static_cast<std::int64_t>(c) : c >= kFar ? std::int64_t{4000000000000000000} :
           c <= -kFar ? std::int64_t{-4000000000000000000} : std::int64_t{0};
  };
  std::unordered_map<std::uint64_t, std::vector<std::uint32_t>> grid;
  for (std::uint32_t i = 0; i < b.positions.size(); ++i) {
    const Vec3 p = b.positions[i];
    grid[key(cell_of(p.x), cell_of(p.y), cell_of(p.z))].push_back(i);
  }
  std::vector<std::uint32_t> match(a.positions.size(), UINT32_MAX);
  std::size_t unmatched = 0;
  double worst_unmatched = 0;
  // The nearest-distance search for an unmatched vertex reads all of B: bounded in all.
  const std::size_t searched = std::max<std::size_t>(1, std::min<std::size_t>(1000, 100000000 / (b.positions.size() + 1)));
  for (std::uint32_t i = 0; i < a.positions.size(); ++i) {
    const Vec3 p = a.positions[i];
    double best = INFINITY;
    std::uint32_t best_j = UINT32_MAX;
    std::vector<std::uint32_t>* best_cell = nullptr;
    std::size_t best_k = 0, seen = 0;
    const auto cx = cell_of(p.x), cy = cell_of(p.y), cz = cell_of(p.z);
    // B's vertices still free, in the 27 cells round p; a taken vertex leaves its cell,
    // and the search stops at an exact match or after kMaxCandidates, so that a cloud of
    // a million coincident vertices (issue 10) is matched in linear time.
    for (auto x = cx - 1; x <= cx + 1 && best > 0 && seen < kMaxCandidates; ++x)
      for (auto y = cy - 1; y <= cy + 1 && best > 0 && seen < kMaxCandidates; ++y)
        for (auto z = cz - 1; z <= cz + 1 && best > 0 && seen < kMaxCandidates; ++z) {
          auto it = grid.find(key(x, y, z));
          if (it == grid.end()) continue;
          std::vector<std::uint32_t>& cell_list = it->second;
          for (std::size_t k = 0; k < cell_list.size() && best > 0 && seen < kMaxCandidates; ++k, ++seen) {
            const double d = length(b.positions[cell_list[k]] - p);
            if (d <= tolerance && d < best) best = d, best_j = cell_list[k], best_cell = &cell_list, best_k = k;
          }
        }
    if (best_j == UINT32_MAX) {
      // How far off is it? A bounded search keeps a large, very different mesh cheap.
      if (unmatched++ < searched) {
        double nearest = INFINITY;
        for (const Vec3& q : b.positions) nearest = std::min(nearest, length(q - p));
        worst_unmatched = std::max(worst_unmatched, nearest);
      }
      continue;
    }
    match[i] = best_j;
    (*best_cell)[best_k] = best_cell->back();  // taken: out of the grid
    best_cell->pop_back();
    out.max_deviation = std::max(out.max_deviation, best);
  }
  if (unmatched > 0) {
    differ(std::to_string(unmatched) + " of " + std::to_string(a.positions.size()) + " vertices have no match within " +
           message_number(tolerance) + " (the farthest is " + message_number(worst_unmatched) + " from any vertex of B)");
    out.max_deviation = std::max(out.max_deviation, worst_unmatched);
    return;
  }
  // Triangles as the positions of B's vertices they join, so that coincident vertices
  // (a seam) matched the other way round still make the same triangles.
  using Corners = std::array<std::array<double, 3>, 3>;
  auto corners = [&](Triangle t) {
    t = canonical_by_position(t, b.positions);
    Corners c;
    for (int k = 0; k < 3; ++k) c[k] = {b.positions[t[k]].x, b.positions[t[k]].y, b.positions[t[k]].z};
    return c;
  };
  std::vector<Corners> mapped, theirs;
  mapped.reserve(a.triangles.size());
  for (const Triangle& t : a.triangles) mapped.push_back(corners({match[t[0]], match[t[1]], match[t[2]]}));
  for (const Triangle& t : b.triangles) theirs.push_back(corners(t));
  std::sort(mapped.begin(), mapped.end());
  std::sort(theirs.begin(), theirs.end());
  std::vector<Corners> missing;
  std::set_difference(mapped.begin(), mapped.end(), theirs.begin(), theirs.end(), std::back_inserter(missing));
  if (!missing.empty())
    differ(std::to_string(missing.size()) + " of " + std::to_string(a.triangles.size()) +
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

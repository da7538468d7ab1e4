// The column: a closed body inflated from its outline, after Teddy (Igarashi et al.
// 1999), the chordal axis; the triangle classes are the sculpture paper's (section 5,
// Fig. 8). See column.h for the contract.
//
// 1. The chordal axis of the boundary-only CDT (analysis.mesh, whose vertices are the
//    ring). An edge is internal when it is not an edge of the ring (ring edges join ring
//    vertices i and i + 1 mod n) and the triangle across it was kept by the fold
//    analysis's Teddy pruning (sculpture paper section 6.2, Fig. 9). A sleeve (two
//    internal edges) adds the segment joining their midpoints, a junction (three) the
//    segments from its centroid to theirs, a terminal (one) nothing: its edge's midpoint
//    already ends a neighbour's segment. A kept triangle with no internal edge (the ring
//    is one triangle, or pruning took every branch around it) is a one-point axis at its
//    centroid.
// 2. For every vertex p of the front: d its distance to the ring (0 on it), s its
//    distance to the axis, R = d + s the local radius (exactly the radius of a disc, whose
//    axis is its centre, or the half-width of a strip, whose axis is its middle line),
//    and the height h = sqrt(d (2R - d)) of a circle of radius R about the axis, with R
//    first smoothed over the mesh (Teddy smooths its inflated mesh too) and d <= R.
// 3. The body: the front sheet at plane_z + h over every vertex, the back sheet at
//    plane_z - back * h over the interior ones, sharing the ring; the back's triangles
//    wound the other way, so that every face looks outward.
#include "surface/column.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <functional>
#include <queue>
#include <unordered_map>
#include <utility>
#include <vector>

#include "cutout/lattice.h"
#include "cgal/triangulate.h"
#include "geometry/mesh_normals.h"
#include "geometry/polyline.h"

namespace orchid {
namespace {

// Passes of neighbour averaging of the local radius (step 2).
constexpr int kRadiusSmoothing = 12;
// How far inside the ring the layout's collar runs, in spacings.
constexpr double kCollar = 0.4;

constexpr std::uint32_t kNone = UINT32_MAX;

// Cells per side at most, so that a long thin outline does not make a huge grid.
constexpr int kMaxCellsPerSide = 1024;

struct Segment {
  Vec2 a, b;  // a == b for a one-point axis
};

std::uint64_t edge_key(std::uint32_t u, std::uint32_t v) {
  return std::uint64_t{std::min(u, v)} << 32 | std::max(u, v);
}

// Whether u and v are next to each other on a ring of n vertices.
bool ring_neighbours(std::uint32_t u, std::uint32_t v, std::size_t n) { return (u + 1) % n == v || (v + 1) % n == u; }

// Distances from points to the nearest of a set of segments, over a uniform grid of
// about one cell per segment, each segment listed in every cell its bounding box meets.
// A query searches square rings of cells outward from its own until no unseen segment
// can be nearer: near the segments it looks at a few cells, and at worst at all of them.
class SegmentGrid {
 public:
  // `bounds` must hold every point that will be asked about.
  SegmentGrid(std::vector<Segment> segments, Box2 bounds) : segments_(std::move(segments)) {
    for (const Segment& s : segments_) bounds.add(s.a), bounds.add(s.b);
    origin_ = bounds.lo;
    const Vec2 size = bounds.size();
    const double extent = std::max(size.x, size.y);
    cell_ = std::sqrt(size.x * size.y / static_cast<double>(std::max<std::size_t>(segments_.size(), 1)));
    cell_ = std::max(cell_, extent / kMaxCellsPerSide);
    if (!(cell_ > 0)) cell_ = extent > 0 ? extent : 1;
    nx_ = std::min(kMaxCellsPerSide, static_cast<int>(size.x / cell_) + 1);
    ny_ = std::min(kMaxCellsPerSide, static_cast<int>(size.y / cell_) + 1);

    // The cells' lists, packed: cell c holds items_[start_[c] .. start_[c + 1]).
    start_.assign(static_cast<std::size_t>(nx_) * ny_ + 1, 0);
    auto for_cells = [&](const Segment& s, auto&& f) {
      const int i0 = column(std::min(s.a.x, s.b.x)), i1 = column(std::max(s.a.x, s.b.x));
      const int j0 = row(std::min(s.a.y, s.b.y)), j1 = row(std::max(s.a.y, s.b.y));
      for (int j = j0; j <= j1; ++j)
        for (int i = i0; i <= i1; ++i) f(index(i, j));
    };
    for (const Segment& s : segments_) for_cells(s, [&](std::size_t c) { ++start_[c + 1]; });
    for (std::size_t c = 1; c < start_.size(); ++c) start_[c] += start_[c - 1];
    items_.resize(start_.back());
    std::vector<std::uint32_t> fill(start_.begin(), start_.end() - 1);
    for (std::size_t k = 0; k < segments_.size(); ++k)
      for_cells(segments_[k], [&](std::size_t c) { items_[fill[c]++] = static_cast<std::uint32_t>(k); });
  }

  // The distance from p to the nearest segment (infinite when there is none).
  double distance(Vec2 p) const {
    if (segments_.empty()) return INFINITY;
    const int ci = column(p.x), cj = row(p.y);
    const int reach = std::max({ci, cj, nx_ - 1 - ci, ny_ - 1 - cj});
    double best = INFINITY;
    auto visit = [&](int i, int j) {
      if (i < 0 || j < 0 || i >= nx_ || j >= ny_) return;
      const std::size_t c = index(i, j);
      for (std::uint32_t k = start_[c]; k < start_[c + 1]; ++k) {
        const Segment& s = segments_[items_[k]];
        best = std::min(best, distance_to_segment(p, s.a, s.b));
      }
    };
    for (int k = 0; k <= reach; ++k) {
      if (k == 0) {
        visit(ci, cj);
      } else {
        for (int i = ci - k; i <= ci + k; ++i) visit(i, cj - k), visit(i, cj + k);
        for (int j = cj - k + 1; j <= cj + k - 1; ++j) visit(ci - k, j), visit(ci + k, j);
      }
      // A segment not seen yet lies only in rings k + 1 and beyond: k whole cells away.
      if (best <= k * cell_) break;
    }
    return best;
  }

 private:
  int column(double x) const { return std::clamp(static_cast<int>((x - origin_.x) / cell_), 0, nx_ - 1); }
  int row(double y) const { return std::clamp(static_cast<int>((y - origin_.y) / cell_), 0, ny_ - 1); }
  std::size_t index(int i, int j) const { return static_cast<std::size_t>(j) * nx_ + i; }

  std::vector<Segment> segments_;
  Vec2 origin_;
  double cell_ = 1;
  int nx_ = 1, ny_ = 1;
  std::vector<std::uint32_t> start_, items_;
};

// Step 1. The triangles pruning kept, not all of them (their classes are then the
// analysis's `reclassified` ones): the boundary-only CDT of a round outline, whose points
// are nearly cocircular, is a tree of junctions over chords whose midpoints lie all over
// the disc, and the unpruned axis reaching them dents the body wherever it passes off
// the centre. Measured on a disc of radius 10, the height's rms error against the
// hemisphere is 2.7 with the unpruned axis and 1.2 with the pruned one; on a strip both
// are exact along its middle.
std::vector<Segment> chordal_axis(const FoldAnalysis& analysis) {
  const FlatMesh& m = analysis.mesh;
  const std::size_t n = m.vertices.size(), count = m.triangles.size();
  auto kept = [&](std::size_t t) { return t >= analysis.pruned.size() || !analysis.pruned[t]; };

  // across[t][k]: the triangle on the other side of edge k (t[k] -> t[k + 1]).
  std::vector<std::array<std::uint32_t, 3>> across(count, {kNone, kNone, kNone});
  std::unordered_map<std::uint64_t, std::pair<std::uint32_t, int>> open;
  open.reserve(2 * count);
  for (std::uint32_t t = 0; t < count; ++t)
    for (int k = 0; k < 3; ++k) {
      const auto [it, inserted] = open.try_emplace(edge_key(m.triangles[t][k], m.triangles[t][(k + 1) % 3]), t, k);
      if (!inserted) {
        across[t][k] = it->second.first;
        across[it->second.first][it->second.second] = t;
      }
    }

  std::vector<Segment> axis;
  std::vector<Vec2> internal_midpoints;  // for the fallback below
  for (std::size_t t = 0; t < count; ++t) {
    if (!kept(t)) continue;
    const Triangle& tri = m.triangles[t];
    std::array<Vec2, 3> mid;
    int internal = 0;
    for (int k = 0; k < 3; ++k) {
      const std::uint32_t u = tri[k], v = tri[(k + 1) % 3], other = across[t][k];
      if (ring_neighbours(u, v, n) || other == kNone || !kept(other)) continue;
      mid[internal++] = (m.vertices[u] + m.vertices[v]) * 0.5;
    }
    const Vec2 centroid = (m.vertices[tri[0]] + m.vertices[tri[1]] + m.vertices[tri[2]]) * (1.0 / 3);
    if (internal == 0) {
      axis.push_back({centroid, centroid});  // alone: a one-point axis
    } else if (internal == 1) {
      internal_midpoints.push_back(mid[0]);  // a terminal
    } else if (internal == 2) {
      axis.push_back({mid[0], mid[1]});  // a sleeve
    } else {
      for (const Vec2& q : mid) axis.push_back({centroid, q});  // a junction
    }
  }
  // Two terminals back to back (a ring of four vertices): the midpoint of their edge.
  if (axis.empty())
    for (const Vec2& q : internal_midpoints) axis.push_back({q, q});
  return axis;
}

// Appends triangle t, with each edge k (t[k] -> t[k + 1]) that has a midpoint mid[k]
// split there, as triangles wound the same way.
void append_split(const Triangle& t, const std::array<std::uint32_t, 3>& mid, std::vector<Triangle>& out) {
  const int splits = (mid[0] != kNone) + (mid[1] != kNone) + (mid[2] != kNone);
  if (splits == 0) {
    out.push_back(t);
  } else if (splits == 1) {
    const int k = mid[0] != kNone ? 0 : mid[1] != kNone ? 1 : 2;
    const std::uint32_t a = t[k], b = t[(k + 1) % 3], c = t[(k + 2) % 3], m = mid[k];
    out.push_back({a, m, c});
    out.push_back({m, b, c});
  } else if (splits == 2) {
    const int k = mid[0] == kNone ? 0 : mid[1] == kNone ? 1 : 2;  // the edge c -> a left whole
    const std::uint32_t c = t[k], a = t[(k + 1) % 3], b = t[(k + 2) % 3];
    const std::uint32_t ab = mid[(k + 1) % 3], bc = mid[(k + 2) % 3];
    out.push_back({ab, b, bc});
    out.push_back({a, ab, bc});
    out.push_back({a, bc, c});
  } else {
    const std::uint32_t ab = mid[0], bc = mid[1], ca = mid[2];
    out.push_back({t[0], ab, ca});
    out.push_back({ab, t[1], bc});
    out.push_back({ca, bc, t[2]});
    out.push_back({ab, bc, ca});
  }
}

}  // namespace

// Every vertex's distance to the ring (the first `ring_size` vertices, in order), by a
// Dijkstra sweep through the mesh that hands each vertex's nearest ring edge on to its
// neighbours, who try it and the edges either side of it: O(V log V), where asking a
// grid of the ring's edges costs a deep vertex every edge within its depth (O(V^1.5) on
// a disc). It is exact wherever the nearest edge is reached through nearer vertices,
// which is everywhere on a fine lattice but for ties between far parts of the ring.
std::vector<double> ring_depths(const std::vector<Vec2>& v, std::size_t ring_size,
                                const std::vector<std::vector<std::uint32_t>>& next) {
  std::vector<double> depth(v.size(), INFINITY);
  std::vector<std::uint32_t> edge(v.size(), kNone);
  using Entry = std::pair<double, std::uint32_t>;
  std::priority_queue<Entry, std::vector<Entry>, std::greater<Entry>> queue;
  for (std::uint32_t i = 0; i < ring_size; ++i) depth[i] = 0, edge[i] = i, queue.push({0, i});
  const auto n = static_cast<std::uint32_t>(ring_size);
  while (!queue.empty()) {
    const auto [d, u] = queue.top();
    queue.pop();
    if (d > depth[u]) continue;
    for (std::uint32_t w : next[u]) {
      if (w < ring_size) continue;
      for (std::uint32_t e : {(edge[u] + n - 1) % n, edge[u], (edge[u] + 1) % n}) {
        const double dw = distance_to_segment(v[w], v[e], v[(e + 1) % n]);
        if (dw < depth[w]) depth[w] = dw, edge[w] = e, queue.push({dw, w});
      }
    }
  }
  for (double& d : depth)
    if (!std::isfinite(d)) d = 0;  // a vertex no edge reaches (none in a connected mesh)
  return depth;
}

FlatMesh column_layout(const std::vector<Vec2>& ring, double spacing) {
  // A collar of points a little inside each ring vertex, on the bisector of its corner,
  // and the lattice kept clear of it: the body's flanks stand almost upright there, and
  // one row of long triangles from the ring to the lattice would shade in saw teeth.
  const std::size_t n = ring.size();
  Box2 box;
  for (Vec2 p : ring) box.add(p);
  std::vector<Segment> edges;
  for (std::size_t i = 0; i < n; ++i) edges.push_back({ring[i], ring[(i + 1) % n]});
  const SegmentGrid to_ring(std::move(edges), box);
  std::vector<Vec2> points;
  for (std::size_t i = 0; i < n; ++i) {
    const Vec2 p = ring[i], a = ring[(i + n - 1) % n], b = ring[(i + 1) % n];
    auto inward = [](Vec2 from, Vec2 to) {  // left of a counter-clockwise edge
      const Vec2 d = to - from;
      const double len = length(d);
      return len > 0 ? Vec2{-d.y / len, d.x / len} : Vec2{0, 0};
    };
    Vec2 bisector = inward(a, p) + inward(p, b);
    const double len = length(bisector);
    if (!(len > 1e-9)) continue;
    const Vec2 q = p + bisector * (kCollar * spacing / len);
    if (!point_in_ring(ring, q) || to_ring.distance(q) < 0.75 * kCollar * spacing) continue;
    if (!points.empty() && distance(points.back(), q) < 0.75 * kCollar * spacing) continue;
    points.push_back(q);
  }
  if (points.size() > 1 && distance(points.front(), points.back()) < 0.75 * kCollar * spacing) points.pop_back();
  const std::vector<Vec2> lattice = interior_lattice(ring, spacing, (kCollar + 0.5) * spacing);
  points.insert(points.end(), lattice.begin(), lattice.end());
  return triangulate_ring(ring, points);
}

Mesh3 build_column(const FlatMesh& flat, const FoldAnalysis& analysis, double plane_z, double back) {
  back = std::max(back, 0.0);
  const std::size_t ring_size = flat.boundary_count;

  // The front's vertices and triangles: flat's, with every chord split at its midpoint
  // (see column.h: the two sheets would otherwise meet all along it).
  std::vector<Vec2> front = flat.vertices;
  std::vector<Triangle> front_triangles;
  front_triangles.reserve(flat.triangles.size());
  std::unordered_map<std::uint64_t, std::uint32_t> chord_midpoint;
  for (const Triangle& t : flat.triangles) {
    std::array<std::uint32_t, 3> mid{kNone, kNone, kNone};
    for (int k = 0; k < 3; ++k) {
      const std::uint32_t u = t[k], v = t[(k + 1) % 3];
      if (u >= ring_size || v >= ring_size || ring_neighbours(u, v, ring_size)) continue;
      const auto [it, inserted] = chord_midpoint.try_emplace(edge_key(u, v), static_cast<std::uint32_t>(front.size()));
      if (inserted) front.push_back((flat.vertices[u] + flat.vertices[v]) * 0.5);
      mid[k] = it->second;
    }
    append_split(t, mid, front_triangles);
  }

  // Step 2: the heights.
  Box2 box;
  for (const Vec2& p : flat.vertices) box.add(p);
  std::vector<std::vector<std::uint32_t>> next(front.size());
  for (const Triangle& t : front_triangles)
    for (int k = 0; k < 3; ++k) next[t[k]].push_back(t[(k + 1) % 3]), next[t[(k + 1) % 3]].push_back(t[k]);
  const std::vector<double> depth = ring_depths(front, ring_size, next);  // d

  std::vector<Segment> axis = chordal_axis(analysis);
  if (axis.empty() && !front.empty()) {
    // No triangles in the analysis: the deepest vertex, the centre of the widest disc.
    const Vec2 deepest = front[static_cast<std::size_t>(std::max_element(depth.begin(), depth.end()) - depth.begin())];
    axis.push_back({deepest, deepest});
  }
  const SegmentGrid to_axis(std::move(axis), box);
  // The local radius, smoothed over the mesh as Teddy smooths its inflated mesh: the
  // chordal axis of a coarse triangulation wanders off the middle and jumps where
  // branches meet, and the raw radius would dent and lump the body there.
  std::vector<double> radius(front.size());
  for (std::size_t i = 0; i < front.size(); ++i) radius[i] = depth[i] + to_axis.distance(front[i]);
  for (int pass = 0; pass < kRadiusSmoothing; ++pass) {
    std::vector<double> smoothed = radius;
    for (std::size_t i = 0; i < front.size(); ++i) {
      if (next[i].empty()) continue;
      double sum = 0;
      for (std::uint32_t j : next[i]) sum += radius[j];
      smoothed[i] = 0.5 * radius[i] + 0.5 * sum / static_cast<double>(next[i].size());
    }
    radius.swap(smoothed);
  }
  std::vector<double> height(front.size(), 0.0);  // h
  for (std::size_t i = ring_size; i < front.size(); ++i) {
    const double d = std::min(depth[i], radius[i]);
    height[i] = std::sqrt(std::max(0.0, d * (2 * radius[i] - d)));
  }

  // Step 3: the body. Back copies of the interior vertices follow the front's.
  const std::size_t front_count = front.size();
  auto back_of = [&](std::uint32_t i) {
    return i < ring_size ? i : static_cast<std::uint32_t>(front_count + (i - ring_size));
  };
  const Vec2 size = box.size();
  const double width = size.x > 0 ? size.x : 1, tall = size.y > 0 ? size.y : 1;
  auto uv = [&](Vec2 p) { return Vec2{(p.x - box.lo.x) / width, (box.hi.y - p.y) / tall}; };

  Mesh3 mesh;
  const std::size_t vertex_count = 2 * front_count - std::min(ring_size, front_count);
  mesh.positions.reserve(vertex_count);
  mesh.uvs.reserve(vertex_count);
  for (std::size_t i = 0; i < front_count; ++i) {
    mesh.positions.push_back({front[i].x, front[i].y, plane_z + height[i]});
    mesh.uvs.push_back(uv(front[i]));
  }
  for (std::size_t i = ring_size; i < front_count; ++i) {
    mesh.positions.push_back({front[i].x, front[i].y, plane_z - back * height[i]});
    mesh.uvs.push_back(uv(front[i]));
  }
  mesh.triangles = front_triangles;
  mesh.triangles.reserve(2 * front_triangles.size());
  for (const Triangle& t : front_triangles) mesh.triangles.push_back({back_of(t[0]), back_of(t[2]), back_of(t[1])});
  recompute_normals(mesh);
  return mesh;
}

}  // namespace orchid

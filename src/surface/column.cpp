// The column: a closed body inflated from its outline, after Teddy (Igarashi et al.
// 1999); the triangle classes are the sculpture paper's (section 5, Fig. 8). See
// column.h for the contract.
//
// 1. The chordal axis of the pruned boundary-only CDT (surface/chordal_axis.h).
// 2. For every vertex p of the front: d its distance to the ring (0 on it;
//    surface/ring_distance.h), s its distance to the axis, R = d + s the local radius
//    (exactly the radius of a disc, whose axis is its centre, or the half-width of a
//    strip, whose axis is its middle line), and the height h = sqrt(d (2R - d)) of a
//    circle of radius R about the axis, with R first smoothed over the mesh (Teddy
//    smooths its inflated mesh too) and d <= R.
// 3. The body: the front sheet at plane_z + h over every vertex, the back sheet at
//    plane_z - back * h over the interior ones, sharing the ring; the back's triangles
//    wound the other way, so that every face looks outward.
#include "surface/column.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <unordered_map>
#include <utility>
#include <vector>

#include "geometry/mesh_adjacency.h"
#include "geometry/mesh_normals.h"
#include "geometry/ring_index.h"
#include "geometry/segment_grid.h"
#include "surface/chordal_axis.h"
#include "surface/ring_distance.h"

namespace orchid {
namespace {

// Passes of neighbour averaging of the local radius (step 2).
constexpr int kRadiusSmoothing = 12;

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

// The front's vertices and triangles: flat's, with every chord split at its midpoint
// (see column.h: the two sheets would otherwise meet all along it).
struct Front {
  std::vector<Vec2> vertices;
  std::vector<Triangle> triangles;
};

Front split_chords(const FlatMesh& flat) {
  const std::size_t ring_size = flat.boundary_count;
  Front front{flat.vertices, {}};
  front.triangles.reserve(flat.triangles.size());
  std::unordered_map<std::uint64_t, std::uint32_t> chord_midpoint;
  for (const Triangle& t : flat.triangles) {
    std::array<std::uint32_t, 3> mid{kNone, kNone, kNone};
    for (int k = 0; k < 3; ++k) {
      const std::uint32_t u = t[k], v = t[(k + 1) % 3];
      if (u >= ring_size || v >= ring_size || ring_neighbours(u, v, ring_size)) continue;
      const auto [it, inserted] =
          chord_midpoint.try_emplace(undirected_edge_key(u, v), static_cast<std::uint32_t>(front.vertices.size()));
      if (inserted) front.vertices.push_back((flat.vertices[u] + flat.vertices[v]) * 0.5);
      mid[k] = it->second;
    }
    append_split(t, mid, front.triangles);
  }
  return front;
}

// Step 2: the height h of every front vertex (0 on the ring). `box` holds flat's vertices.
std::vector<double> heights(const Front& front, std::size_t ring_size, const TeddyTriangulation& teddy, Box2 box) {
  const std::vector<Vec2>& v = front.vertices;
  const VertexNeighbours next = vertex_neighbours(front.triangles, v.size());
  const std::vector<double> depth = ring_distances(v, ring_size, next);  // d

  std::vector<Segment> axis = chordal_axis(teddy);
  if (axis.empty() && !v.empty()) {
    // No triangles in the analysis: the deepest vertex, the centre of the widest disc.
    const Vec2 deepest = v[static_cast<std::size_t>(std::max_element(depth.begin(), depth.end()) - depth.begin())];
    axis.push_back({deepest, deepest});
  }
  const SegmentGrid to_axis(std::move(axis), box);
  // The local radius, smoothed over the mesh as Teddy smooths its inflated mesh: the
  // chordal axis of a coarse triangulation wanders off the middle and jumps where
  // branches meet, and the raw radius would dent and lump the body there.
  std::vector<double> radius(v.size());
  for (std::size_t i = 0; i < v.size(); ++i) radius[i] = depth[i] + to_axis.distance(v[i]);
  for (int pass = 0; pass < kRadiusSmoothing; ++pass) {
    std::vector<double> smoothed = radius;
    for (std::size_t i = 0; i < v.size(); ++i) {
      if (next[i].empty()) continue;
      double sum = 0;
      for (std::uint32_t j : next[i]) sum += radius[j];
      smoothed[i] = 0.5 * radius[i] + 0.5 * sum / static_cast<double>(next[i].size());
    }
    radius.swap(smoothed);
  }
  std::vector<double> height(v.size(), 0.0);  // h
  for (std::size_t i = ring_size; i < v.size(); ++i) {
    const double d = std::min(depth[i], radius[i]);
    height[i] = std::sqrt(std::max(0.0, d * (2 * radius[i] - d)));
  }
  return height;
}

}  // namespace

Mesh3 build_column(const FlatMesh& flat, const TeddyTriangulation& teddy, double plane_z, double back) {
  back = std::max(back, 0.0);
  const std::size_t ring_size = flat.boundary_count;
  const Front front = split_chords(flat);
  Box2 box;
  for (const Vec2& p : flat.vertices) box.add(p);
  const std::vector<double> height = heights(front, ring_size, teddy, box);

  // Step 3: the body. Back copies of the interior vertices follow the front's.
  const std::size_t front_count = front.vertices.size();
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
    const Vec2 p = front.vertices[i];
    mesh.positions.push_back({p.x, p.y, plane_z + height[i]});
    mesh.uvs.push_back(uv(p));
  }
  for (std::size_t i = ring_size; i < front_count; ++i) {
    const Vec2 p = front.vertices[i];
    mesh.positions.push_back({p.x, p.y, plane_z - back * height[i]});
    mesh.uvs.push_back(uv(p));
  }
  mesh.triangles = front.triangles;
  mesh.triangles.reserve(2 * front.triangles.size());
  for (const Triangle& t : front.triangles) mesh.triangles.push_back({back_of(t[0]), back_of(t[2]), back_of(t[1])});
  recompute_normals(mesh);
  return mesh;
}

}  // namespace orchid

// Sharp edges of a folded sheet. See sharp_edges.h.
#include "geometry/sharp_edges.h"

#include <cmath>
#include <numeric>

#include "geometry/mesh_normals.h"

namespace orchid {
namespace {

// The triangles about each vertex, as offsets into one list (compressed rows).
struct Incidence {
  std::vector<std::uint32_t> start, triangles;
};

Incidence incidence(const std::vector<Triangle>& triangles, std::size_t vertex_count) {
  Incidence in;
  in.start.assign(vertex_count + 1, 0);
  for (const Triangle& t : triangles)
    for (std::uint32_t v : t) ++in.start[v + 1];
  std::partial_sum(in.start.begin(), in.start.end(), in.start.begin());
  in.triangles.resize(in.start.back());
  std::vector<std::uint32_t> fill(in.start.begin(), in.start.end() - 1);
  for (std::uint32_t i = 0; i < triangles.size(); ++i)
    for (std::uint32_t v : triangles[i]) in.triangles[fill[v]++] = i;
  return in;
}

// Whether triangles a and b share a corner other than v (an edge through v).
bool share_edge(const Triangle& a, const Triangle& b, std::uint32_t v) {
  for (std::uint32_t x : a)
    if (x != v && (x == b[0] || x == b[1] || x == b[2])) return true;
  return false;
}

int root(std::vector<int>& parent, int i) {
  while (parent[static_cast<std::size_t>(i)] != i) i = parent[static_cast<std::size_t>(i)] = parent[static_cast<std::size_t>(parent[static_cast<std::size_t>(i)])];
  return i;
}

}  // namespace

void split_sharp_edges(Mesh3& mesh, double degrees) {
  const double min_cos = std::cos(degrees * M_PI / 180);
  std::vector<Vec3> face(mesh.triangles.size());
  for (std::size_t i = 0; i < face.size(); ++i) {
    const Triangle& t = mesh.triangles[i];
    const Vec3 n = cross(mesh.positions[t[1]] - mesh.positions[t[0]], mesh.positions[t[2]] - mesh.positions[t[0]]);
    face[i] = length(n) > 0 ? normalized(n) : Vec3{0, 0, 0};
  }
  const Incidence in = incidence(mesh.triangles, mesh.positions.size());
  const auto vertex_count = static_cast<std::uint32_t>(mesh.positions.size());
  for (std::uint32_t v = 0; v < vertex_count; ++v) {
    const std::uint32_t* fan = in.triangles.data() + in.start[v];
    const int k = static_cast<int>(in.start[v + 1] - in.start[v]);
    std::vector<int> parent(static_cast<std::size_t>(k));
    std::iota(parent.begin(), parent.end(), 0);
    for (int a = 0; a < k; ++a)
      for (int b = a + 1; b < k; ++b) {
        const Vec3 na = face[fan[a]], nb = face[fan[b]];
        const bool smooth = length(na) == 0 || length(nb) == 0 || dot(na, nb) >= min_cos;
        if (smooth && share_edge(mesh.triangles[fan[a]], mesh.triangles[fan[b]], v))
          parent[static_cast<std::size_t>(root(parent, b))] = root(parent, a);
      }
    // The first triangle's fan keeps v; each other fan gets a copy.
    std::vector<std::uint32_t> copy_of(static_cast<std::size_t>(k), v);
    for (int a = 0; a < k; ++a) {
      const int r = root(parent, a);
      if (r == root(parent, 0)) continue;
      if (copy_of[static_cast<std::size_t>(r)] == v) {
        copy_of[static_cast<std::size_t>(r)] = static_cast<std::uint32_t>(mesh.positions.size());
        mesh.positions.push_back(mesh.positions[v]);
        mesh.normals.push_back(mesh.normals[v]);
        if (mesh.uvs.size() > v) mesh.uvs.push_back(mesh.uvs[v]);
      }
      for (std::uint32_t& corner : mesh.triangles[fan[a]])
        if (corner == v) corner = copy_of[static_cast<std::size_t>(r)];
    }
  }
  recompute_normals(mesh);
}

}  // namespace orchid

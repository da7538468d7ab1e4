#include "mesh_checks.h"

#include <algorithm>
#include <cmath>
#include <map>

namespace orchid::test {

double total_area(const FlatMesh& mesh) {
  double sum = 0;
  for (const Triangle& t : mesh.triangles) {
    const Vec2 a = mesh.vertices[t[0]], b = mesh.vertices[t[1]], c = mesh.vertices[t[2]];
    sum += 0.5 * cross(b - a, c - a);
  }
  return sum;
}

double min_angle_degrees(const FlatMesh& mesh) {
  double worst = 180;
  for (const Triangle& t : mesh.triangles)
    for (int k = 0; k < 3; ++k) {
      const Vec2 a = mesh.vertices[t[k]], b = mesh.vertices[t[(k + 1) % 3]], c = mesh.vertices[t[(k + 2) % 3]];
      const double cosine = dot(b - a, c - a) / (length(b - a) * length(c - a));
      worst = std::min(worst, std::acos(std::clamp(cosine, -1.0, 1.0)) * 180 / M_PI);
    }
  return worst;
}

::testing::AssertionResult is_manifold_disk(const FlatMesh& mesh) {
  std::map<std::pair<std::uint32_t, std::uint32_t>, int> directed;
  std::vector<int> used(mesh.vertices.size(), 0);
  for (const Triangle& t : mesh.triangles) {
    const Vec2 a = mesh.vertices[t[0]], b = mesh.vertices[t[1]], c = mesh.vertices[t[2]];
    if (!(cross(b - a, c - a) > 0))
      return ::testing::AssertionFailure() << "triangle " << t[0] << " " << t[1] << " " << t[2] << " is not counter-clockwise";
    for (int k = 0; k < 3; ++k) {
      used[t[k]] = 1;
      if (++directed[{t[k], t[(k + 1) % 3]}] > 1)
        return ::testing::AssertionFailure() << "directed edge " << t[k] << "->" << t[(k + 1) % 3] << " used twice";
    }
  }
  const std::size_t n = mesh.boundary_count;
  std::size_t edges = 0;
  for (const auto& [e, count] : directed) {
    const bool reverse = directed.count({e.second, e.first}) > 0;
    const bool ring_edge = e.first < n && e.second < n && (e.second == (e.first + 1) % n);
    if (ring_edge && reverse)
      return ::testing::AssertionFailure() << "ring edge " << e.first << "->" << e.second << " has triangles on both sides";
    if (!ring_edge && !reverse)
      return ::testing::AssertionFailure() << "edge " << e.first << "->" << e.second << " is on the border but not a ring edge";
    edges += reverse ? 1 : 2;  // each interior edge is seen twice
  }
  edges /= 2;
  for (std::size_t i = 0; i < n; ++i)
    if (!directed.count({static_cast<std::uint32_t>(i), static_cast<std::uint32_t>((i + 1) % n)}))
      return ::testing::AssertionFailure() << "ring edge " << i << "->" << (i + 1) % n << " is missing";
  for (std::size_t i = 0; i < used.size(); ++i)
    if (!used[i]) return ::testing::AssertionFailure() << "vertex " << i << " is in no triangle";
  const long euler = static_cast<long>(mesh.vertices.size()) - static_cast<long>(edges) +
                     static_cast<long>(mesh.triangles.size());
  if (euler != 1) return ::testing::AssertionFailure() << "V - E + F = " << euler << ", not 1";
  return ::testing::AssertionSuccess();
}

std::vector<std::array<double, 3>> sorted_positions(const Mesh3& mesh, double mirror_x) {
  std::vector<std::array<double, 3>> out;
  for (const Vec3& p : mesh.positions) out.push_back({std::isnan(mirror_x) ? p.x : 2 * mirror_x - p.x, p.y, p.z});
  std::sort(out.begin(), out.end());
  return out;
}

}  // namespace orchid::test

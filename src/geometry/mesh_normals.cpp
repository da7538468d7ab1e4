#include "geometry/mesh_normals.h"

namespace orchid {

void recompute_normals(Mesh3& mesh) {
  std::vector<Vec3> sum(mesh.positions.size(), Vec3{0, 0, 0});
  for (const Triangle& t : mesh.triangles) {
    const Vec3 n = cross(mesh.positions[t[1]] - mesh.positions[t[0]], mesh.positions[t[2]] - mesh.positions[t[0]]);
    for (std::uint32_t i : t) sum[i] = sum[i] + n;
  }
  mesh.normals.resize(mesh.positions.size(), Vec3{0, 0, 1});
  for (std::size_t i = 0; i < sum.size(); ++i)
    if (length(sum[i]) > 0) mesh.normals[i] = normalized(sum[i]);
}

}  // namespace orchid

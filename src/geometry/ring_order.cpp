#include "geometry/ring_order.h"

#include <utility>

namespace orchid {

void reverse_ring(FlatMesh& flat, Mesh3& mesh) {
  const std::size_t ring = flat.boundary_count;
  auto renumber = [ring](std::uint32_t k) { return k == 0 || k >= ring ? k : static_cast<std::uint32_t>(ring - k); };
  auto permute = [&](auto& values) {
    if (values.size() < ring) return;
    auto old = values;
    for (std::uint32_t k = 0; k < ring; ++k) values[renumber(k)] = old[k];
  };
  permute(flat.vertices);
  permute(mesh.positions);
  permute(mesh.normals);
  permute(mesh.uvs);
  for (std::vector<Triangle>* list : {&flat.triangles, &mesh.triangles})
    for (Triangle& t : *list) t = {renumber(t[0]), renumber(t[2]), renumber(t[1])};
}

}  // namespace orchid

// The dual graph of a boundary-only triangulation and the walks through its kept
// triangles. See triangle_dual.h.
#include "cutout/triangle_dual.h"

namespace orchid {

TriangleDual triangle_dual(const FlatMesh& mesh) { return {triangle_neighbours(mesh.triangles)}; }

std::uint32_t kept_neighbour(const TriangleDual& dual, const std::vector<char>& pruned, std::uint32_t t, int k) {
  const std::uint32_t nb = dual.neighbour[t][static_cast<std::size_t>(k)];
  return nb != kNone && is_kept(pruned, nb) ? nb : kNone;
}

int silhouette_edges(const TriangleDual& dual, const std::vector<char>& pruned, std::uint32_t t) {
  int silhouette = 0;
  for (int k = 0; k < 3; ++k) silhouette += kept_neighbour(dual, pruned, t, k) == kNone;
  return silhouette;
}

std::optional<DualStep> step_from(const TriangleDual& dual, const std::vector<char>& pruned, std::uint32_t from,
                                  std::uint32_t prev) {
  std::optional<DualStep> step;
  for (int k = 0; k < 3; ++k) {
    const std::uint32_t nb = kept_neighbour(dual, pruned, from, k);
    if (nb != kNone && nb != prev) step = DualStep{nb, k};
  }
  return step;
}

std::pair<std::uint32_t, std::uint32_t> triangle_edge(const FlatMesh& mesh, std::uint32_t t, int k) {
  const Triangle& tri = mesh.triangles[t];
  return {tri[static_cast<std::size_t>(k)], tri[static_cast<std::size_t>((k + 1) % 3)]};
}

}  // namespace orchid

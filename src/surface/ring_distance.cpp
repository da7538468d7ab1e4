// Distances to the ring by a Dijkstra sweep through the mesh. See ring_distance.h.
#include "surface/ring_distance.h"

#include <cmath>
#include <cstdint>
#include <functional>
#include <queue>
#include <utility>

#include "geometry/polyline.h"

namespace orchid {

std::vector<double> ring_distances(const std::vector<Vec2>& v, std::size_t ring_size, const VertexNeighbours& next) {
  std::vector<double> depth(v.size(), INFINITY);
  std::vector<std::uint32_t> edge(v.size(), kNone);  // the ring edge that gave the depth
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

}  // namespace orchid

// Flooding a mesh from a crease piece's stretch of the ring, up to the crease's polyline.
#include "sculpt/hinge_flood.h"

#include <algorithm>
#include <cmath>
#include <cstdint>

#include "geometry/polyline.h"

namespace orchid {
namespace {

bool opposite(double a, double b) { return (a > 0 && b < 0) || (a < 0 && b > 0); }

// Whether the edge pq crosses the polyline: properly crosses a segment, or runs through
// one of its bends (where the two segments' tests both see a touch).
bool crosses(const std::vector<Vec2>& hinge, Vec2 p, Vec2 q) {
  for (std::size_t k = 0; k + 1 < hinge.size(); ++k) {
    const Vec2 a = hinge[k], b = hinge[k + 1];
    if (opposite(cross(b - a, p - a), cross(b - a, q - a)) && opposite(cross(q - p, a - p), cross(q - p, b - p)))
      return true;
  }
  for (std::size_t k = 1; k + 1 < hinge.size(); ++k) {
    const Vec2 c = hinge[k];
    if (cross(q - p, c - p) == 0 && dot(c - p, q - p) > 0 && dot(c - q, p - q) > 0) return true;
  }
  return false;
}

}  // namespace

std::vector<char> vertices_off_hinge(const FlatMesh& flat, const VertexNeighbours& next, const FoldableArea& area,
                                     const std::vector<Vec2>& hinge) {
  std::vector<char> in(flat.vertices.size(), 0);
  double total = 0;
  for (std::size_t k = 0; k + 1 < hinge.size(); ++k) total += distance(hinge[k], hinge[k + 1]);
  auto on_hinge = [&](Vec2 q) {
    for (std::size_t k = 0; k + 1 < hinge.size(); ++k)
      if (distance_to_segment(q, hinge[k], hinge[k + 1]) <= 1e-12 * total) return true;
    return false;
  };
  std::vector<std::uint32_t> stack;
  for (std::uint32_t i = 0; i < flat.boundary_count; ++i) {
    if (!area_holds_ring_vertex(area, i, flat.boundary_count)) continue;
    in[i] = 1;
    if (!on_hinge(flat.vertices[i])) stack.push_back(i);
  }
  while (!stack.empty()) {
    const std::uint32_t v = stack.back();
    stack.pop_back();
    for (std::uint32_t w : next[v]) {
      if (in[w] || crosses(hinge, flat.vertices[v], flat.vertices[w])) continue;
      // A ring vertex outside the piece's stretch is on the other side.
      if (w < flat.boundary_count && !area_holds_ring_vertex(area, w, flat.boundary_count)) continue;
      in[w] = 1;
      if (!on_hinge(flat.vertices[w])) stack.push_back(w);
    }
  }
  return in;
}

}  // namespace orchid

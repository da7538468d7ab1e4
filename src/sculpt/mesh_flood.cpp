// Flooding a mesh from an area's stretch of the ring, up to its fold axis.
#include "sculpt/mesh_flood.h"

#include <cmath>

namespace orchid {

std::vector<char> vertices_in(const FlatMesh& flat, const VertexNeighbours& next, const FoldableArea& area, Vec2 from, Vec2 to) {
  std::vector<char> in(flat.vertices.size(), area.whole ? 1 : 0);
  if (area.whole) return in;
  if (area.side != 0) {
    // The default axis spans the part: its side is every vertex beyond the line, in
    // however many pieces the line cuts the part; those on the line stay.
    const double on_line = 1e-9 * dot(to - from, to - from);  // as default_area counts it
    for (std::size_t i = 0; i < in.size(); ++i) in[i] = area.side * cross(to - from, flat.vertices[i] - from) > on_line;
    return in;
  }
  auto crosses_axis = [&](Vec2 p, Vec2 q) {
    const double d1 = cross(to - from, p - from), d2 = cross(to - from, q - from);
    const double d3 = cross(q - p, from - p), d4 = cross(q - p, to - p);
    return ((d1 > 0 && d2 < 0) || (d1 < 0 && d2 > 0)) && ((d3 > 0 && d4 < 0) || (d3 < 0 && d4 > 0));
  };
  // On the axis between its ends: such a vertex touches both sides (a hinge is a row of
  // mesh edges, cutout/cutout_surface.h), so it is held but never flooded from.
  auto on_axis = [&](Vec2 q) {
    return std::fabs(cross(to - from, q - from)) <= 1e-12 * dot(to - from, to - from) && dot(q - from, to - from) >= 0 &&
           dot(q - to, from - to) >= 0;
  };
  std::vector<std::uint32_t> stack;
  for (std::uint32_t i = 0; i < flat.boundary_count; ++i) {
    if (!area_holds_ring_vertex(area, i, flat.boundary_count)) continue;
    in[i] = 1;
    // The axis's own ends touch both sides: the flood does not start from them.
    if (area.polygon.empty() && (i == area.ring_begin || i == area.ring_end)) continue;
    if (on_axis(flat.vertices[i])) continue;
    stack.push_back(i);
  }
  while (!stack.empty()) {
    const std::uint32_t v = stack.back();
    stack.pop_back();
    for (std::uint32_t w : next[v]) {
      if (in[w] || crosses_axis(flat.vertices[v], flat.vertices[w])) continue;
      // Nor does it pass through a vertex on the axis line between its ends.
      if (on_axis(flat.vertices[w])) {
        in[w] = 1;
        continue;
      }
      // A ring vertex outside the area's stretch is on the other side.
      if (w < flat.boundary_count && !area_holds_ring_vertex(area, w, flat.boundary_count)) continue;
      in[w] = 1;
      stack.push_back(w);
    }
  }
  return in;
}

}  // namespace orchid

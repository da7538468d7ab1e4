// The chordal axis of the pruned Teddy triangulation (Igarashi et al. 1999). See
// chordal_axis.h.
#include "surface/chordal_axis.h"

#include <array>

#include "cutout/triangle_dual.h"
#include "geometry/ring_index.h"

namespace orchid {

// The triangles pruning kept, not all of them (their classes are then the
// analysis's `reclassified` ones): the boundary-only CDT of a round outline, whose points
// are nearly cocircular, is a tree of junctions over chords whose midpoints lie all over
// the disc, and the unpruned axis reaching them dents the body wherever it passes off
// the centre. Measured on a disc of radius 10, the height's rms error against the
// hemisphere is 2.7 with the unpruned axis and 1.2 with the pruned one; on a strip both
// are exact along its middle.
std::vector<Segment> chordal_axis(const TeddyTriangulation& teddy) {
  const FlatMesh& m = teddy.mesh;
  const std::size_t n = m.vertices.size();
  const TriangleDual dual = triangle_dual(m);

  std::vector<Segment> axis;
  std::vector<Vec2> internal_midpoints;  // for the fallback below
  for (std::uint32_t t = 0; t < m.triangles.size(); ++t) {
    if (!is_kept(teddy.pruned, t)) continue;
    const Triangle& tri = m.triangles[t];
    std::array<Vec2, 3> mid;
    int internal = 0;
    for (int k = 0; k < 3; ++k) {
      const auto [u, v] = triangle_edge(m, t, k);
      if (ring_neighbours(u, v, n) || kept_neighbour(dual, teddy.pruned, t, k) == kNone) continue;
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

}  // namespace orchid

// The column's layout: the ring, a collar just inside it and the interior lattice. See
// column_layout.h.
#include "surface/column_layout.h"

#include <utility>

#include "cutout/lattice.h"
#include "cgal/triangulate.h"
#include "geometry/polyline.h"
#include "geometry/segment_grid.h"

namespace orchid {
namespace {

// How far inside the ring the layout's collar runs, in spacings.
constexpr double kCollar = 0.4;

}  // namespace

FlatMesh column_layout(const std::vector<Vec2>& ring, double spacing) {
  // A collar of points a little inside each ring vertex, on the bisector of its corner,
  // and the lattice kept clear of it: the body's flanks stand almost upright there, and
  // one row of long triangles from the ring to the lattice would shade in saw teeth.
  const std::size_t n = ring.size();
  Box2 box;
  for (Vec2 p : ring) box.add(p);
  std::vector<Segment> edges;
  for (std::size_t i = 0; i < n; ++i) edges.push_back({ring[i], ring[(i + 1) % n]});
  const SegmentGrid to_ring(std::move(edges), box);
  std::vector<Vec2> points;
  for (std::size_t i = 0; i < n; ++i) {
    const Vec2 p = ring[i], a = ring[(i + n - 1) % n], b = ring[(i + 1) % n];
    auto inward = [](Vec2 from, Vec2 to) {  // left of a counter-clockwise edge
      const Vec2 d = to - from;
      const double len = length(d);
      return len > 0 ? Vec2{-d.y / len, d.x / len} : Vec2{0, 0};
    };
    Vec2 bisector = inward(a, p) + inward(p, b);
    const double len = length(bisector);
    if (!(len > 1e-9)) continue;
    const Vec2 q = p + bisector * (kCollar * spacing / len);
    if (!point_in_ring(ring, q) || to_ring.distance(q) < 0.75 * kCollar * spacing) continue;
    if (!points.empty() && distance(points.back(), q) < 0.75 * kCollar * spacing) continue;
    points.push_back(q);
  }
  if (points.size() > 1 && distance(points.front(), points.back()) < 0.75 * kCollar * spacing) points.pop_back();
  const std::vector<Vec2> lattice = interior_lattice(ring, spacing, (kCollar + 0.5) * spacing);
  points.insert(points.end(), lattice.begin(), lattice.end());
  return triangulate_ring(ring, points);
}

}  // namespace orchid

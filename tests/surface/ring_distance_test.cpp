// Rules of the distances to the ring through the mesh.
#include "surface/ring_distance.h"

#include <gtest/gtest.h>

#include <cmath>
#include <variant>

#include "cutout/cutout_surface.h"
#include "geometry/polyline.h"
#include "preprocess/outline.h"
#include "shapes.h"

namespace orchid {
namespace {

double brute_distance(const std::vector<Vec2>& ring, Vec2 p) {
  double best = INFINITY;
  for (std::size_t k = 0; k < ring.size(); ++k)
    best = std::min(best, distance_to_segment(p, ring[k], ring[(k + 1) % ring.size()]));
  return best;
}

TEST(RingDistances, AreExactOnTheLatticeOfASquare) {
  const std::vector<Vec2> ring = std::get<PreparedOutline>(prepare_outline(test::rectangle(10, 10), 0.5)).ring;
  const FlatMesh f = build_cutout_surface(ring, 0.5);
  const std::vector<double> d =
      ring_distances(f.vertices, f.boundary_count, vertex_neighbours(f.triangles, f.vertices.size()));
  ASSERT_EQ(d.size(), f.vertices.size());
  for (std::size_t i = 0; i < f.boundary_count; ++i) EXPECT_EQ(d[i], 0) << "ring vertex " << i;
  for (std::size_t i = f.boundary_count; i < f.vertices.size(); ++i)
    EXPECT_EQ(d[i], brute_distance(ring, f.vertices[i])) << "vertex " << i;
}

TEST(RingDistances, AreCloseOnADisc) {
  const std::vector<Vec2> ring = std::get<PreparedOutline>(prepare_outline(test::circle(200, 6), 0.4)).ring;
  const FlatMesh f = build_cutout_surface(ring, 0.4);
  const std::vector<double> d =
      ring_distances(f.vertices, f.boundary_count, vertex_neighbours(f.triangles, f.vertices.size()));
  for (std::size_t i = f.boundary_count; i < f.vertices.size(); ++i) {
    EXPECT_GE(d[i], brute_distance(ring, f.vertices[i])) << "vertex " << i;  // a real edge's distance
    EXPECT_NEAR(d[i], brute_distance(ring, f.vertices[i]), 0.1 * 0.4) << "vertex " << i;
  }
}

TEST(RingDistances, GiveZeroToAVertexTheMeshDoesNotReach) {
  // A triangle on the ring and a vertex in no triangle.
  const std::vector<Vec2> v{{0, 0}, {4, 0}, {0, 4}, {1, 1}, {9, 9}};
  const std::vector<Triangle> triangles{{0, 1, 3}, {1, 2, 3}, {2, 0, 3}};
  const std::vector<double> d = ring_distances(v, 3, vertex_neighbours(triangles, v.size()));
  EXPECT_EQ(d[3], 1);  // to the edge 2 -> 0 (x = 0) and 0 -> 1 (y = 0)
  EXPECT_EQ(d[4], 0);
}

}  // namespace
}  // namespace orchid

#include "cgal/ring_is_simple.h"
#include "cgal/triangulate.h"

#include <gtest/gtest.h>

#include "geometry/polyline.h"
#include "mesh_checks.h"
#include "shapes.h"

namespace orchid {
namespace {

TEST(RingIsSimple, TellsASimpleRingFromABowTie) {
  EXPECT_TRUE(ring_is_simple(test::wavy(500, 10, 0.3, 5)));
  EXPECT_FALSE(ring_is_simple({{0, 0}, {2, 2}, {2, 0}, {0, 2}}));
}

TEST(TriangulateRing, CoversAConcaveRingExactlyAndKeepsEveryEdge) {
  const auto ring = test::dumbbell(0.7);
  const FlatMesh mesh = triangulate_ring(ring);
  EXPECT_TRUE(test::is_manifold_disk(mesh));
  EXPECT_NEAR(test::total_area(mesh), signed_area(ring), 1e-9 * signed_area(ring));
  EXPECT_EQ(mesh.triangles.size(), ring.size() - 2);  // a polygon's triangulation
}

TEST(TriangulateRing, MakesNoFlatTrianglesFromCollinearPoints) {
  // Long runs of exactly collinear points, the case of sculpture paper 6.3.
  std::vector<Vec2> ring;
  for (int i = 0; i < 50; ++i) ring.push_back({double(i), 0});
  for (int i = 0; i < 10; ++i) ring.push_back({50, double(i)});
  for (int i = 0; i < 50; ++i) ring.push_back({50 - double(i), 10});
  for (int i = 0; i < 10; ++i) ring.push_back({0, 10 - double(i)});
  const FlatMesh mesh = triangulate_ring(ring);
  EXPECT_TRUE(test::is_manifold_disk(mesh));
  EXPECT_NEAR(test::total_area(mesh), 500, 1e-9);
}

TEST(TriangulateRing, AgreesWithThePolylineConstraintWay) {
  const auto ring = test::wavy(400, 10, 0.3, 6);
  const FlatMesh fast = triangulate_ring(ring);
  const FlatMesh slow = triangulate_ring_as_polyline_constraint(ring);
  EXPECT_EQ(fast.triangles, slow.triangles);
}

TEST(TriangulateRing, GivesTheSameTrianglesEveryTime) {
  const auto ring = test::circle(300, 10);  // all points cocircular: the Delaunay choice is open
  EXPECT_EQ(triangulate_ring(ring).triangles, triangulate_ring(ring).triangles);
}

}  // namespace
}  // namespace orchid

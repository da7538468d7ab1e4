// Rules of Teddy's classes and pruning (Igarashi et al. 1999; sculpture paper Fig. 8,
// section 6.2 and Fig. 9).
#include "cutout/teddy_pruning.h"

#include <gtest/gtest.h>

#include "cgal/triangulate.h"
#include "cutout_shapes.h"
#include "geometry/ring_index.h"
#include "shapes.h"

namespace orchid {
namespace {

using test::count_class;

TEST(ClassOf, NamesTwoSilhouetteEdgesATerminalOneASleeveNoneAJunction) {
  EXPECT_EQ(class_of(3), TriangleClass::Terminal);  // a lone triangle
  EXPECT_EQ(class_of(2), TriangleClass::Terminal);
  EXPECT_EQ(class_of(1), TriangleClass::Sleeve);
  EXPECT_EQ(class_of(0), TriangleClass::Junction);
}

TEST(TeddyClasses, CountsSilhouetteEdgesAsTeddyDoes) {
  // A rectangle's boundary-only triangulation: two triangles, each with two edges on
  // the silhouette (Fig. 8).
  const TeddyTriangulation t = teddy_triangulation(test::rectangle(4, 1));
  ASSERT_EQ(t.mesh.triangles.size(), 2u);
  EXPECT_EQ(t.classes[0], TriangleClass::Terminal);
  EXPECT_EQ(t.classes[1], TriangleClass::Terminal);
}

TEST(TeddyClasses, MakeAStripTwoTerminalsAndSleevesBetween) {
  const TeddyTriangulation t = teddy_triangulation(test::nudged_strip());
  ASSERT_EQ(t.mesh.triangles.size(), 8u);
  EXPECT_EQ(count_class(t, TriangleClass::Terminal, false), 2u);
  EXPECT_EQ(count_class(t, TriangleClass::Sleeve, false), 6u);
  // The terminals are the two triangles at the ends, with a short end of the strip each.
  for (std::size_t i = 0; i < t.classes.size(); ++i) {
    if (t.classes[i] != TriangleClass::Terminal) continue;
    const Triangle& tri = t.mesh.triangles[i];
    const bool at_an_end = (ring_neighbours(tri[0], tri[1], 10) && ring_neighbours(tri[1], tri[2], 10)) ||
                           (ring_neighbours(tri[1], tri[2], 10) && ring_neighbours(tri[2], tri[0], 10)) ||
                           (ring_neighbours(tri[2], tri[0], 10) && ring_neighbours(tri[0], tri[1], 10));
    EXPECT_TRUE(at_an_end) << "triangle " << i;
    const double x = t.mesh.vertices[tri[0]].x + t.mesh.vertices[tri[1]].x + t.mesh.vertices[tri[2]].x;
    EXPECT_TRUE(x <= 2 || x >= 10) << "triangle " << i;  // within a unit of either end
  }
}

TEST(TeddyPruning, PrunesNothingWithoutAJunctionToPruneBackTo) {
  const TeddyTriangulation t = teddy_triangulation(test::nudged_strip());
  for (std::size_t i = 0; i < t.classes.size(); ++i) {
    EXPECT_FALSE(t.pruned[i]) << "triangle " << i;
    EXPECT_EQ(t.reclassified[i], t.classes[i]) << "triangle " << i;
  }
}

TEST(TeddyPruning, PrunesTheCornersOfARectangleDownToOneChain) {
  // Resampling makes junctions near the corners; the corners fit their semicircles.
  const TeddyTriangulation t = teddy_triangulation(test::prepared(test::rectangle(30, 8, {-15, -4}), 0.7));
  EXPECT_GT(count_class(t, TriangleClass::Junction, false), 0u);
  EXPECT_EQ(count_class(t, TriangleClass::Junction, true), 0u);
  EXPECT_EQ(count_class(t, TriangleClass::Terminal, true), 2u);
  EXPECT_GT(std::count(t.pruned.begin(), t.pruned.end(), 1), 0);
}

TEST(TeddyPruning, KeepsTheThreeLobesOfATrefoilAboutOneJunction) {
  const TeddyTriangulation t = teddy_triangulation(test::prepared(test::trefoil(), 1.0));
  EXPECT_EQ(count_class(t, TriangleClass::Junction, true), 1u);
  EXPECT_EQ(count_class(t, TriangleClass::Terminal, true), 3u);
  // Each kept terminal is out in a lobe, beyond the concavities at radius 4.
  for (std::size_t i = 0; i < t.classes.size(); ++i) {
    if (t.pruned[i] || t.reclassified[i] != TriangleClass::Terminal) continue;
    const Triangle& tri = t.mesh.triangles[i];
    const Vec2 centroid = (t.mesh.vertices[tri[0]] + t.mesh.vertices[tri[1]] + t.mesh.vertices[tri[2]]) * (1.0 / 3);
    EXPECT_GT(length(centroid), 10);
  }
}

TEST(TeddyPruning, ReclassifiesEveryKeptTriangleByItsKeptNeighbours) {
  for (const auto& ring : {test::prepared(test::trefoil(), 1.0), test::prepared(test::circle(6, 15), 0.7),
                           test::prepared(test::h_shape(), 0.7)}) {
    const TeddyTriangulation t = teddy_triangulation(ring);
    const TriangleDual dual = triangle_dual(t.mesh);
    for (std::uint32_t i = 0; i < t.classes.size(); ++i) {
      EXPECT_EQ(t.classes[i], class_of(silhouette_edges(dual, {}, i)));
      if (!t.pruned[i]) {
        EXPECT_EQ(t.reclassified[i], class_of(silhouette_edges(dual, t.pruned, i)));
      }
    }
  }
}

TEST(TeddyPruning, NeverPrunesATriangleAwayFromTheOthers) {
  // A branch is pruned whole, back to its junction: the kept triangles stay connected.
  const TeddyTriangulation t = teddy_triangulation(test::prepared(test::h_shape(), 0.7));
  const TriangleDual dual = triangle_dual(t.mesh);
  std::vector<std::uint32_t> stack;
  std::vector<char> seen(t.classes.size(), 0);
  for (std::uint32_t i = 0; i < t.classes.size() && stack.empty(); ++i)
    if (!t.pruned[i]) stack.push_back(i), seen[i] = 1;
  while (!stack.empty()) {
    const std::uint32_t i = stack.back();
    stack.pop_back();
    for (int k = 0; k < 3; ++k) {
      const std::uint32_t nb = kept_neighbour(dual, t.pruned, i, k);
      if (nb != kNone && !seen[nb]) seen[nb] = 1, stack.push_back(nb);
    }
  }
  for (std::size_t i = 0; i < t.classes.size(); ++i) EXPECT_EQ(bool(seen[i]), !t.pruned[i]) << "triangle " << i;
}

TEST(TeddyTriangulation, OfARingIsItsBoundaryOnlyTriangulationClassified) {
  const std::vector<Vec2> ring = test::prepared(test::dumbbell(0.5), 0.7);
  const TeddyTriangulation t = teddy_triangulation(ring);
  FlatMesh mesh = triangulate_ring(ring);
  EXPECT_EQ(t.mesh.vertices, mesh.vertices);
  EXPECT_EQ(t.mesh.triangles, mesh.triangles);
  const TriangleDual dual = triangle_dual(mesh);
  const TeddyTriangulation same = teddy_triangulation(std::move(mesh), dual);
  EXPECT_EQ(t.classes, same.classes);
  EXPECT_EQ(t.pruned, same.pruned);
  EXPECT_EQ(t.reclassified, same.reclassified);
}

}  // namespace
}  // namespace orchid

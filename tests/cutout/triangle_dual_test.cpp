// Rules of the triangle dual: adjacency across shared edges, and walks through the kept
// triangles.
#include "cutout/triangle_dual.h"

#include <gtest/gtest.h>

#include "cgal/triangulate.h"
#include "geometry/ring_index.h"
#include "shapes.h"

namespace orchid {
namespace {

using Across = std::array<std::uint32_t, 3>;

// A strip 3 x 1 and a triangulation of it: a path of triangles 0 - 2 - 1 - 4 - 3 - 5.
FlatMesh strip() {
  FlatMesh m;
  m.vertices = {{0, 0}, {1, 0}, {2, 0}, {3, 0}, {3, 1}, {2, 1}, {1, 1}, {0, 1}};
  m.boundary_count = 8;
  m.triangles = {{0, 1, 7}, {1, 2, 6}, {1, 6, 7}, {2, 3, 5}, {2, 5, 6}, {3, 4, 5}};
  return m;
}

TEST(TriangleDual, LinksEachTriangleToThoseAcrossItsEdges) {
  const TriangleDual dual = triangle_dual(strip());
  ASSERT_EQ(dual.neighbour.size(), 6u);
  EXPECT_EQ(dual.neighbour[0], (Across{kNone, 2, kNone}));
  EXPECT_EQ(dual.neighbour[1], (Across{kNone, 4, 2}));
  EXPECT_EQ(dual.neighbour[2], (Across{1, kNone, 0}));
  EXPECT_EQ(dual.neighbour[3], (Across{kNone, 5, 4}));
  EXPECT_EQ(dual.neighbour[4], (Across{3, kNone, 1}));
  EXPECT_EQ(dual.neighbour[5], (Across{kNone, kNone, 3}));
}

TEST(TriangleDual, HasNoLinkExactlyAcrossTheRingsEdgesOfABoundaryOnlyTriangulation) {
  const std::vector<Vec2> ring = test::wavy(60, 10, 0.3, 4);
  const FlatMesh m = triangulate_ring(ring);
  const TriangleDual dual = triangle_dual(m);
  std::size_t open = 0;
  for (std::uint32_t t = 0; t < m.triangles.size(); ++t)
    for (int k = 0; k < 3; ++k) {
      const auto [u, v] = triangle_edge(m, t, k);
      const std::uint32_t nb = dual.neighbour[t][k];
      EXPECT_EQ(nb == kNone, ring_neighbours(u, v, ring.size())) << "triangle " << t << " edge " << k;
      if (nb == kNone) {
        ++open;
        continue;
      }
      // The link runs both ways.
      const auto& back = dual.neighbour[nb];
      EXPECT_TRUE(back[0] == t || back[1] == t || back[2] == t);
    }
  EXPECT_EQ(open, ring.size());
}

TEST(KeptNeighbour, HidesPrunedTriangles) {
  const TriangleDual dual = triangle_dual(strip());
  std::vector<char> pruned(6, 0);
  EXPECT_EQ(kept_neighbour(dual, pruned, 2, 0), 1u);
  pruned[1] = 1;
  EXPECT_EQ(kept_neighbour(dual, pruned, 2, 0), kNone);
  EXPECT_EQ(kept_neighbour(dual, pruned, 2, 2), 0u);
  EXPECT_EQ(kept_neighbour(dual, {}, 2, 0), 1u);  // an empty mask keeps every triangle
}

TEST(SilhouetteEdges, CountsEdgesWithNoKeptTriangleAcross) {
  const TriangleDual dual = triangle_dual(strip());
  EXPECT_EQ(silhouette_edges(dual, {}, 0), 2);
  EXPECT_EQ(silhouette_edges(dual, {}, 2), 1);
  std::vector<char> pruned(6, 0);
  pruned[1] = 1;
  EXPECT_EQ(silhouette_edges(dual, pruned, 2), 2);
  pruned[0] = 1;
  EXPECT_EQ(silhouette_edges(dual, pruned, 2), 3);
}

TEST(StepFrom, GoesOnToTheNeighbourNotComeFrom) {
  const TriangleDual dual = triangle_dual(strip());
  const auto on = step_from(dual, {}, 2, 0);
  ASSERT_TRUE(on.has_value());
  EXPECT_EQ(on->to, 1u);
  EXPECT_EQ(on->edge, 0);
  const auto back = step_from(dual, {}, 2, 1);
  ASSERT_TRUE(back.has_value());
  EXPECT_EQ(back->to, 0u);
  EXPECT_EQ(back->edge, 2);
}

TEST(StepFrom, TakesTheLaterEdgeAtTheStartOfAWalk) {
  const TriangleDual dual = triangle_dual(strip());
  const auto step = step_from(dual, {}, 2, kNone);
  ASSERT_TRUE(step.has_value());
  EXPECT_EQ(step->to, 0u);  // across edge 2, not edge 0
  EXPECT_EQ(step->edge, 2);
}

TEST(StepFrom, StopsAtADeadEndOrAPrunedTriangle) {
  const TriangleDual dual = triangle_dual(strip());
  EXPECT_FALSE(step_from(dual, {}, 0, 2).has_value());
  std::vector<char> pruned(6, 0);
  pruned[1] = 1;
  EXPECT_FALSE(step_from(dual, pruned, 2, 0).has_value());
}

TEST(TriangleEdge, RunsFromCornerKToTheNext) {
  const FlatMesh m = strip();
  EXPECT_EQ(triangle_edge(m, 4, 0), (std::pair<std::uint32_t, std::uint32_t>{2, 5}));
  EXPECT_EQ(triangle_edge(m, 4, 2), (std::pair<std::uint32_t, std::uint32_t>{6, 2}));
}

}  // namespace
}  // namespace orchid

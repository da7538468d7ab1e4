// Rules of the mesh adjacency: orders of the vertex neighbours, and triangles across edges.
#include "geometry/mesh_adjacency.h"

#include <gtest/gtest.h>

namespace orchid {
namespace {

using Indices = std::vector<std::uint32_t>;

// A square split along its diagonal 0-2, and a triangle on its edge 2-3.
const std::vector<Triangle> kSquare{{0, 1, 2}, {0, 2, 3}, {3, 2, 4}};

TEST(VertexNeighbours, ListsEachTrianglesEdgesBothWaysInTriangleOrder) {
  const VertexNeighbours next = vertex_neighbours(kSquare, 6);
  ASSERT_EQ(next.size(), 6u);
  // For each triangle, k = 0, 1, 2: next[t[k]] gets t[k + 1], then next[t[k + 1]] gets t[k].
  EXPECT_EQ(next[0], (Indices{1, 2, 2, 3}));
  EXPECT_EQ(next[1], (Indices{0, 2}));
  EXPECT_EQ(next[2], (Indices{1, 0, 0, 3, 3, 4}));
  EXPECT_EQ(next[3], (Indices{2, 0, 2, 4}));
  EXPECT_EQ(next[4], (Indices{2, 3}));
  EXPECT_TRUE(next[5].empty());  // in no triangle
}

TEST(TriangleNeighbours, LinksTheTrianglesOnEitherSideOfEachSharedEdge) {
  const TriangleNeighbours across = triangle_neighbours(kSquare);
  ASSERT_EQ(across.size(), 3u);
  // Edge k of t runs from t[k] to t[k + 1].
  EXPECT_EQ(across[0], (std::array<std::uint32_t, 3>{kNone, kNone, 1}));  // 2 -> 0
  EXPECT_EQ(across[1], (std::array<std::uint32_t, 3>{0, 2, kNone}));      // 0 -> 2, 2 -> 3
  EXPECT_EQ(across[2], (std::array<std::uint32_t, 3>{1, kNone, kNone}));  // 3 -> 2
}

TEST(TriangleNeighbours, FindsNoNeighbourForALoneTriangle) {
  EXPECT_EQ(triangle_neighbours({{0, 1, 2}})[0], (std::array<std::uint32_t, 3>{kNone, kNone, kNone}));
  EXPECT_TRUE(triangle_neighbours({}).empty());
}

TEST(UndirectedEdgeKey, IsTheSameBothWaysRoundAndDiffersBetweenEdges) {
  EXPECT_EQ(undirected_edge_key(3, 7), undirected_edge_key(7, 3));
  EXPECT_NE(undirected_edge_key(3, 7), undirected_edge_key(3, 8));
  EXPECT_NE(undirected_edge_key(0, 1), undirected_edge_key(1, 2));
  EXPECT_NE(undirected_edge_key(1, 0x10000), undirected_edge_key(0x10000, 0x10001));
}

}  // namespace
}  // namespace orchid

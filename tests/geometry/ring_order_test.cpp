// Rules of turning a layout's ring round.
#include "geometry/ring_order.h"

#include <gtest/gtest.h>

#include "geometry/polyline.h"

namespace orchid {
namespace {

// A clockwise square ring 0..3 about one interior vertex 4, and a mesh over it with
// one extra vertex (5) beyond the layout's.
struct Layout {
  FlatMesh flat;
  Mesh3 mesh;
};

Layout clockwise_square() {
  Layout l;
  l.flat.vertices = {{0, 0}, {0, 2}, {2, 2}, {2, 0}, {1, 1}};
  l.flat.boundary_count = 4;
  l.flat.triangles = {{0, 1, 4}, {1, 2, 4}, {2, 3, 4}, {3, 0, 4}};  // clockwise, as the ring
  for (std::size_t i = 0; i < l.flat.vertices.size(); ++i) {
    const Vec2 p = l.flat.vertices[i];
    l.mesh.positions.push_back({p.x, p.y, static_cast<double>(i)});
    l.mesh.normals.push_back({0, 0, static_cast<double>(i)});
    l.mesh.uvs.push_back({static_cast<double>(i), 0});
  }
  l.mesh.positions.push_back({9, 9, 9});
  l.mesh.triangles = l.flat.triangles;
  return l;
}

TEST(ReverseRing, WalksTheRingBackwardsFromTheSameFirstVertex) {
  Layout l = clockwise_square();
  const Layout before = l;
  reverse_ring(l.flat, l.mesh);
  // Ring vertex k becomes ring - k (0 stays); interior vertices keep their places.
  const std::vector<std::size_t> from{0, 3, 2, 1, 4};
  for (std::size_t i = 0; i < from.size(); ++i) {
    EXPECT_EQ(l.flat.vertices[i], before.flat.vertices[from[i]]) << i;
    EXPECT_EQ(l.mesh.positions[i], before.mesh.positions[from[i]]) << i;
    EXPECT_EQ(l.mesh.normals[i], before.mesh.normals[from[i]]) << i;
    EXPECT_EQ(l.mesh.uvs[i], before.mesh.uvs[from[i]]) << i;
  }
  EXPECT_EQ(l.mesh.positions[5], before.mesh.positions[5]);                           // beyond the layout: untouched
  EXPECT_GT(signed_area({l.flat.vertices.begin(), l.flat.vertices.begin() + 4}), 0);  // now counter-clockwise
}

TEST(ReverseRing, TurnsEveryTriangleOverOnTheNewNumbering) {
  Layout l = clockwise_square();
  reverse_ring(l.flat, l.mesh);
  // {0, 1, 4} renumbered is {0, 3, 4}, turned over {0, 4, 3}.
  const std::vector<Triangle> expected{{0, 4, 3}, {3, 4, 2}, {2, 4, 1}, {1, 4, 0}};
  EXPECT_EQ(l.flat.triangles, expected);
  EXPECT_EQ(l.mesh.triangles, expected);
  for (const Triangle& t : l.flat.triangles) {
    const Vec2 a = l.flat.vertices[t[0]], b = l.flat.vertices[t[1]], c = l.flat.vertices[t[2]];
    EXPECT_GT(cross(b - a, c - a), 0);  // every triangle counter-clockwise again
  }
}

TEST(ReverseRing, LeavesListsShorterThanTheRingAlone) {
  Layout l = clockwise_square();
  l.mesh.uvs.clear();
  l.mesh.normals.resize(2);
  const Layout before = l;
  reverse_ring(l.flat, l.mesh);
  EXPECT_TRUE(l.mesh.uvs.empty());
  EXPECT_EQ(l.mesh.normals[1], before.mesh.normals[1]);
  EXPECT_EQ(l.mesh.positions[1], before.mesh.positions[3]);
}

TEST(ReverseRing, WithNoRingOnlyTurnsTheMeshsTrianglesOver) {
  FlatMesh flat;
  Mesh3 mesh;
  mesh.positions = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}};
  mesh.triangles = {{0, 1, 2}};
  reverse_ring(flat, mesh);
  EXPECT_EQ(mesh.triangles, (std::vector<Triangle>{{0, 2, 1}}));
  EXPECT_EQ(mesh.positions[1], (Vec3{1, 0, 0}));
}

}  // namespace
}  // namespace orchid

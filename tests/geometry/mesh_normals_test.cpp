// Rules of the vertex normals: area-weighted, facing the counter-clockwise side, and
// kept where no face gives one.
#include "geometry/mesh_normals.h"

#include <gtest/gtest.h>

namespace orchid {
namespace {

void expect_near(Vec3 a, Vec3 b) {
  EXPECT_NEAR(a.x, b.x, 1e-12);
  EXPECT_NEAR(a.y, b.y, 1e-12);
  EXPECT_NEAR(a.z, b.z, 1e-12);
}

TEST(RecomputeNormals, FacesTheSideFromWhichTrianglesAreCounterClockwise) {
  Mesh3 up;
  up.positions = {{0, 0, 0}, {1, 0, 0}, {1, 1, 0}, {0, 1, 0}};
  up.triangles = {{0, 1, 2}, {0, 2, 3}};
  recompute_normals(up);
  ASSERT_EQ(up.normals.size(), 4u);
  for (const Vec3& n : up.normals) expect_near(n, {0, 0, 1});

  Mesh3 down = up;
  for (Triangle& t : down.triangles) std::swap(t[1], t[2]);
  recompute_normals(down);
  for (const Vec3& n : down.normals) expect_near(n, {0, 0, -1});
}

TEST(RecomputeNormals, WeighsEachFaceByItsArea) {
  // Vertex 0 is shared by a triangle of area 2 facing +z and one of area 0.5 facing +x.
  Mesh3 m;
  m.positions = {{0, 0, 0}, {2, 0, 0}, {0, 2, 0}, {0, 1, 0}, {0, 0, 1}};
  m.triangles = {{0, 1, 2}, {0, 3, 4}};
  recompute_normals(m);
  expect_near(m.normals[0], normalized(Vec3{1, 0, 4}));  // cross products (0, 0, 4) and (1, 0, 0)
  expect_near(m.normals[1], {0, 0, 1});
  expect_near(m.normals[4], {1, 0, 0});
}

TEST(RecomputeNormals, KeepsTheNormalOfAVertexInNoFaceOrWhoseFacesCancel) {
  Mesh3 m;
  m.positions = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {5, 5, 5}};
  m.normals = {{1, 0, 0}, {1, 0, 0}, {1, 0, 0}, {0, 1, 0}};
  m.triangles = {{0, 1, 2}, {0, 2, 1}};  // the same face both ways round
  recompute_normals(m);
  for (int i = 0; i < 3; ++i) expect_near(m.normals[i], {1, 0, 0});
  expect_near(m.normals[3], {0, 1, 0});
}

TEST(RecomputeNormals, GivesAVertexInNoFaceThePlusZNormalWhenItHadNone) {
  Mesh3 m;
  m.positions = {{0, 0, 0}, {1, 0, 0}, {0, 0, 1}, {3, 3, 3}};
  m.triangles = {{0, 1, 2}};
  recompute_normals(m);
  ASSERT_EQ(m.normals.size(), 4u);
  expect_near(m.normals[0], {0, -1, 0});
  expect_near(m.normals[3], {0, 0, 1});
}

}  // namespace
}  // namespace orchid

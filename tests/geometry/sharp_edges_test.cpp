#include "geometry/sharp_edges.h"

#include <gtest/gtest.h>

#include <cmath>

namespace orchid {
namespace {

// Two triangles sharing the edge 0-1, the second turned up about it by `degrees`.
Mesh3 hinge(double degrees) {
  const double a = degrees * M_PI / 180;
  Mesh3 m;
  m.positions = {{0, 0, 0}, {1, 0, 0}, {0.5, -1, 0}, {0.5, std::cos(a), std::sin(a)}};
  m.normals.assign(4, {0, 0, 1});
  m.uvs = {{0, 0}, {1, 0}, {0.5, 1}, {0.5, 0}};
  m.triangles = {{0, 2, 1}, {0, 1, 3}};
  return m;
}

TEST(SharpEdges, SplitsTheVerticesOfASharplyTurnedEdgeSoEachSideShadesFlat) {
  Mesh3 m = hinge(90);
  split_sharp_edges(m, 30);
  ASSERT_EQ(m.positions.size(), 6u);  // 0 and 1 copied
  EXPECT_EQ(m.positions[4], m.positions[0]);
  EXPECT_EQ(m.uvs[5], m.uvs[1]);
  EXPECT_NEAR(m.normals[0].z, 1, 1e-12);  // the flat side's normal, not the average
  EXPECT_NEAR(m.normals[4].y, -1, 1e-12);  // the turned side's own
}

TEST(SharpEdges, LeavesAGentleTurnSmooth) {
  Mesh3 m = hinge(20);
  split_sharp_edges(m, 30);
  EXPECT_EQ(m.positions.size(), 4u);
  EXPECT_GT(m.normals[0].z, 0.9);
  EXPECT_LT(m.normals[0].z, 1 - 1e-3);  // averaged over both faces
}

}  // namespace
}  // namespace orchid

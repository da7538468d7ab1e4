// Snapping a part to the head (sculpture paper section 8.3).
#include "sculpt/snap.h"

#include <gtest/gtest.h>

#include "shapes.h"

namespace orchid {
namespace {

TEST(SnapTranslation, MovesTheNearestPointOntoTheHead) {
  const auto petal = test::rectangle(10, 4, {5, 1});
  EXPECT_EQ(snap_translation(petal, {0, 2}), (Vec2{-5, 0}));
  EXPECT_EQ(snap_translation(petal, {3, 0}), (Vec2{-2, -1}));
}

TEST(SnapTranslation, LeavesAPartThatCoversTheHeadAlone) {
  EXPECT_EQ(snap_translation(test::rectangle(10, 4, {-5, -2}), {0, 0}), (Vec2{0, 0}));
}

TEST(SnapToHead, MovesTheMeshAcrossTheCanvasAndNotInDepth) {
  Mesh3 mesh;
  mesh.positions = {{5, 1, 2}, {15, 5, 3}};
  snap_to_head(mesh, test::rectangle(10, 4, {5, 1}), {0, 2});
  EXPECT_EQ(mesh.positions[0], (Vec3{0, 1, 2}));
  EXPECT_EQ(mesh.positions[1], (Vec3{10, 5, 3}));
}

}  // namespace
}  // namespace orchid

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

}  // namespace
}  // namespace orchid

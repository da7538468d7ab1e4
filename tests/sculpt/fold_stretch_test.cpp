// The stretch figures: Eq. 1's linear law stretches the sheet, the isometric law does not.
#include "sculpt/fold_stretch.h"

#include <gtest/gtest.h>

#include <cmath>

#include "fold_strip.h"

namespace orchid {
namespace {

using test::about_y_axis;

// The strip's points and triangles, 0.05 apart along x.
FlatMesh strip_mesh(const test::Strip& s) { return FlatMesh{s.flat, s.triangles, 0}; }

TEST(WorstStretch, IsZeroForTheFlatSheetAndTheWorstEdgeOtherwise) {
  test::Strip s = test::strip(241);
  const FlatMesh flat = strip_mesh(s);
  EXPECT_EQ(worst_stretch(flat, s.positions), 0);
  for (Vec3& p : s.positions) p = p * 1.5;  // every edge half as long again
  s.positions[3].z = 0.1;                   // and three a little more
  EXPECT_NEAR(worst_stretch(flat, s.positions), std::sqrt(0.05 * 0.05 * 2.25 + 0.01) / 0.05 - 1, 1e-9);
}

TEST(FoldStretch, TheLinearLawStretchesBeyondNinetyDegreesAndTheIsometricDoesNot) {
  const test::Strip s = test::strip(241);
  const FlatMesh flat = strip_mesh(s);
  const FoldStretch gentle = fold_stretch(about_y_axis(30), flat, s.moving, s.positions);
  const FoldStretch steep = fold_stretch(about_y_axis(150), flat, s.moving, s.positions);
  EXPECT_GT(steep.linear, gentle.linear);
  EXPECT_GT(steep.linear, 0.1);
  EXPECT_LT(steep.isometric, 0.01);
  EXPECT_GT(steep.linear, 10 * steep.isometric);
}

}  // namespace
}  // namespace orchid

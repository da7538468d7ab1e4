// Folding rules (sculpture paper 6.4, 6.5, 9) and their properties.
#include "sculpt/fold.h"

#include <gtest/gtest.h>

#include <cmath>

#include "fold_strip.h"

namespace orchid {
namespace {

using test::about_y_axis;
using test::Strip;
using test::strip;

TEST(FoldProfile, DefaultsGiveEquationOneAndRigidityOneIsCardboard) {
  for (double t : {0.0, 0.25, 0.5, 1.0}) {
    EXPECT_DOUBLE_EQ(fold_profile(t, 0.5, 0), t);
    EXPECT_DOUBLE_EQ(fold_profile(t, 0.5, 1), 1);
  }
  EXPECT_LT(fold_profile(0.5, 0.0, 0), 0.5);  // a low arc folds later
  EXPECT_GT(fold_profile(0.5, 1.0, 0), 0.5);  // a high arc earlier
}

TEST(ApplyFold, TurnsEachVertexByAngleTimesDOverDmax) {
  Strip s = strip();
  apply_fold(about_y_axis(80), s.flat, s.moving, s.positions);
  for (std::size_t i = 0; i < s.flat.size(); ++i) {
    if (!s.moving[i]) continue;
    const double d = s.flat[i].x;
    const double turned = std::atan2(s.positions[i].z, s.positions[i].x);
    EXPECT_NEAR(turned, 80 * M_PI / 180 * d / 10, 1e-12);
    EXPECT_NEAR(std::hypot(s.positions[i].x, s.positions[i].z), d, 1e-12);  // a rigid turn about the axis
    EXPECT_EQ(s.positions[i].y, s.flat[i].y);
  }
}

TEST(ApplyFold, NeverMovesTheFixedSideAndLiftsTowardTheViewer) {
  Strip s = strip();
  apply_fold(about_y_axis(30), s.flat, s.moving, s.positions);
  for (std::size_t i = 0; i < s.flat.size(); ++i) {
    if (s.moving[i]) {
      EXPECT_GT(s.positions[i].z, 0);
    } else {
      EXPECT_EQ(s.positions[i], (Vec3{s.flat[i].x, s.flat[i].y, 0}));
    }
  }
}

TEST(ApplyFold, IsContinuousAcrossTheAxis) {
  for (FoldLaw law : {FoldLaw::Linear, FoldLaw::Isometric}) {
    Strip s = strip(12001);
    apply_fold(about_y_axis(150, law), s.flat, s.moving, s.positions);
    // Across the axis (x = 0) neighbours 0.001 apart stay that close: no tear, no kink
    // that jumps (farther out, the linear law stretches the sheet, as it should).
    double worst_jump = 0;
    for (std::size_t i = 2; i < s.flat.size(); i += 2)
      if (std::fabs(s.flat[i].x) < 0.05) worst_jump = std::max(worst_jump, length(s.positions[i] - s.positions[i - 2]));
    EXPECT_LT(worst_jump, 0.0011);
  }
}

TEST(ApplyFold, TheIsometricLawKeepsLengthsAlongTheSheet) {
  for (double degrees : {45.0, 120.0, 179.0}) {
    Strip s = strip(20001);
    apply_fold(about_y_axis(degrees, FoldLaw::Isometric), s.flat, s.moving, s.positions);
    double along = 0;
    for (std::size_t i = 2; i < s.flat.size(); i += 2) along += length(s.positions[i] - s.positions[i - 2]);
    EXPECT_NEAR(along, 12.0, 1e-6 * 12) << degrees;
  }
}

TEST(ApplyFold, TheLinearLawStretchesBeyondNinetyDegrees) {
  Strip s = strip(20001);
  apply_fold(about_y_axis(150), s.flat, s.moving, s.positions);
  double along = 0;
  for (std::size_t i = 2; i < s.flat.size(); i += 2) along += length(s.positions[i] - s.positions[i - 2]);
  EXPECT_GT(along, 12.0 * 1.1);  // section 9: "stretches the foldable area"
}

TEST(ApplyFold, ComposesWithItselfAsOneFold) {
  for (FoldLaw law : {FoldLaw::Linear}) {
    Strip twice = strip(), once = strip();
    apply_fold(about_y_axis(30, law), twice.flat, twice.moving, twice.positions);
    apply_fold(about_y_axis(20, law), twice.flat, twice.moving, twice.positions);
    apply_fold(about_y_axis(50, law), once.flat, once.moving, once.positions);
    for (std::size_t i = 0; i < once.flat.size(); ++i) EXPECT_NEAR(length(twice.positions[i] - once.positions[i]), 0, 1e-9);
  }
}

TEST(ApplyFold, CarriesAFoldedChildAlongRigidlyWithARigidParent) {
  // A child (x > 6) folded first, then its parent (x > 0) folded as cardboard: the
  // child's shape relative to the parent's does not change.
  Strip s = strip();
  std::vector<char> child(s.flat.size());
  for (std::size_t i = 0; i < s.flat.size(); ++i) child[i] = s.flat[i].x > 6;
  FoldSpec c = about_y_axis(60);
  c.origin = {6, 0};
  apply_fold(c, s.flat, child, s.positions);
  const std::vector<Vec3> after_child = s.positions;
  FoldSpec parent = about_y_axis(40);
  parent.rigidity = 1;
  apply_fold(parent, s.flat, s.moving, s.positions);
  // Distances between moved vertices are kept.
  for (std::size_t i = 0; i + 40 < s.flat.size(); i += 40)
    if (s.moving[i] && s.moving[i + 40]) {
      EXPECT_NEAR(length(s.positions[i + 40] - s.positions[i]), length(after_child[i + 40] - after_child[i]), 1e-9);
    }
}

TEST(AngleFromDrag, MakesThePickedPointLookDraggedInTheFrontView) {
  Strip s = strip();
  const FoldSpec f = about_y_axis(0);
  const Vec2 at{8, 0.5}, drag{-3, 0.7};  // toward the axis by 3 (the 0.7 along it is ignored)
  FoldSpec g = f;
  const std::optional<double> angle = angle_from_drag(f, at, drag, 10);
  ASSERT_TRUE(angle);
  ASSERT_GT(*angle, 0);
  g.angle = *angle;
  std::vector<Vec2> one{at};
  std::vector<char> moves{1};
  std::vector<Vec3> pos{{at.x, at.y, 0}};
  // dmax of the strip is 10: fold the point as part of the strip.
  s.flat.push_back(at), s.moving.push_back(1), s.positions.push_back({at.x, at.y, 0});
  apply_fold(g, s.flat, s.moving, s.positions);
  EXPECT_NEAR(s.positions.back().x, 5.0, 1e-9);
  EXPECT_FALSE(angle_from_drag(f, at, {1, 0}, 10));  // away from the axis: no fold shows that
}

TEST(AngleFromDrag, HoldsForTheIsometricLawAndAnArcToo) {
  for (double arc : {0.5, 0.9}) {
    Strip s = strip();
    FoldSpec f = about_y_axis(0, FoldLaw::Isometric);
    f.arc = arc;
    const Vec2 at{8, 0.5};
    const std::optional<double> angle = angle_from_drag(f, at, {-3, 0}, 10);
    ASSERT_TRUE(angle);
    ASSERT_GT(*angle, 0);
    f.angle = *angle;
    s.flat.push_back(at), s.moving.push_back(1), s.positions.push_back({at.x, at.y, 0});
    apply_fold(f, s.flat, s.moving, s.positions);
    EXPECT_NEAR(s.positions.back().x, 5.0, 1e-6) << arc;
  }
}

}  // namespace
}  // namespace orchid

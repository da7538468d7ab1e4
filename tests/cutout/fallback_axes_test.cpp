// Rules of section 6.3's fall-backs: axes from the junctions before pruning, and the
// default axis of Fig. 10.
#include "cutout/fallback_axes.h"

#include <gtest/gtest.h>

#include <cmath>

#include "cutout_shapes.h"
#include "shapes.h"

namespace orchid {
namespace {

using test::analyze;

TEST(FallbackAxes, FindNoSpuriousAxisAtTheCornersOfARectangleOrAHexagon) {
  // Right-angled corners stand exactly on the semicircle of their diagonal: they must be
  // pruned, leaving no concavity and so the default axis of Fig. 10.
  for (const auto& outline :
       {test::rectangle(30, 8, {-15, -4}), test::circle(6, 15), test::rectangle(20, 20, {-10, -10})}) {
    const FoldAnalysis a = analyze(outline, 0.7);
    ASSERT_EQ(a.axes.size(), 1u);
    EXPECT_EQ(a.axes[0].kind, FoldAxis::Kind::Default);
  }
}

TEST(FallbackAxes, FoldAThumbAtItsBase) {
  const std::vector<Vec2> mitten{{0, 0},     {6, -0.5},   {11, 0.5},   {13, 5},     {13.5, 12},    {13, 20},
                                 {11, 26},   {7, 29},     {2, 29.5},   {-3, 28},    {-6, 24},      {-7, 18},
                                 {-7.5, 14}, {-10, 16.5}, {-14, 18.5}, {-17, 17.5}, {-17.5, 14.5}, {-15, 10.5},
                                 {-11, 6},   {-8, 2.5},   {-4, 0.5}};
  const FoldAnalysis a = analyze(mitten, 0.8);
  ASSERT_EQ(a.axes.size(), 1u);
  // One end at the notch between thumb and palm, the other across the thumb's base.
  const Vec2 notch{-7.5, 14};
  const double to_notch = std::min(distance(a.axes[0].from, notch), distance(a.axes[0].to, notch));
  EXPECT_LT(to_notch, 1.0);
}

TEST(FallbackAxes, GiveEachArmOfAUAnAxisAtTheInnerCorner) {
  const FoldAnalysis a = analyze(test::u_shape(), 0.6);
  ASSERT_EQ(a.axes.size(), 2u);
  for (const FoldAxis& axis : a.axes) {
    const bool at_inner_corner = distance(axis.from, {-5, -5}) < 1e-9 || distance(axis.to, {-5, -5}) < 1e-9 ||
                                 distance(axis.from, {5, -5}) < 1e-9 || distance(axis.to, {5, -5}) < 1e-9;
    EXPECT_TRUE(at_inner_corner);
  }
}

TEST(PrePruningJunctionAxes, AreJunctionTerminalAxesOnTheUsArms) {
  const TeddyTriangulation t = teddy_triangulation(test::prepared(test::u_shape(), 0.6));
  ASSERT_EQ(test::count_class(t, TriangleClass::Junction, true), 0u);  // the complication
  AxisList axes(t.mesh.vertices);
  add_pre_pruning_junction_axes(t, axes);
  ASSERT_EQ(axes.axes().size(), 2u);
  for (const FoldAxis& axis : axes.axes()) EXPECT_EQ(axis.kind, FoldAxis::Kind::JunctionTerminal);
  // One on each arm: the left's at x < 0, the right's at x > 0.
  const double x0 = axes.axes()[0].from.x + axes.axes()[0].to.x, x1 = axes.axes()[1].from.x + axes.axes()[1].to.x;
  EXPECT_LT(x0 * x1, 0);
}

TEST(PrePruningJunctionAxes, AddNothingToANearlyConvexOutline) {
  // The hexagon's resampled points made junctions that pruning removed.
  const TeddyTriangulation t = teddy_triangulation(test::prepared(test::circle(6, 15), 0.7));
  ASSERT_GT(test::count_class(t, TriangleClass::Junction, false), 0u);
  AxisList axes(t.mesh.vertices);
  add_pre_pruning_junction_axes(t, axes);
  EXPECT_TRUE(axes.empty());
}

TEST(PrePruningJunctionAxes, AddNothingWithoutAJunctionBeforePruning) {
  // An L, concave, but its triangulation has no junction at all.
  const TeddyTriangulation t = teddy_triangulation({{0, 0}, {4, 0}, {4, 1}, {1, 1}, {1, 4}, {0, 4}});
  ASSERT_EQ(test::count_class(t, TriangleClass::Junction, false), 0u);
  AxisList axes(t.mesh.vertices);
  add_pre_pruning_junction_axes(t, axes);
  EXPECT_TRUE(axes.empty());
}

TEST(DefaultAxis, IsOrthogonalToTheDirectionOfTheFarthestPoint) {
  // A blade pointing up from the head: the default axis runs across it (Fig. 10).
  const FoldAnalysis a = analyze({{-2, 1}, {2, 1}, {2, 30}, {0, 40}, {-2, 30}}, 1.0, {0, 0});
  ASSERT_EQ(a.axes.size(), 1u);
  ASSERT_EQ(a.axes[0].kind, FoldAxis::Kind::Default);
  EXPECT_NEAR(a.axes[0].from.y, a.axes[0].to.y, 1e-9);
  EXPECT_NEAR(a.axes[0].from.y, 1, 1e-9);  // through the point nearest the head
  ASSERT_EQ(a.areas.size(), 1u);
}

TEST(DefaultAxis, ReachesAcrossThePartThroughThePointNearestTheHead) {
  // A blade pointing right from a head at (-5, 3): the axis is upright at x = 0.
  const std::vector<Vec2> blade{{0, 0}, {30, 1}, {40, 3}, {30, 5}, {0, 6}};
  const FoldAxis axis = default_axis(blade, {-5, 3});
  EXPECT_EQ(axis.kind, FoldAxis::Kind::Default);
  const Vec2 along = axis.to - axis.from;
  EXPECT_NEAR(along.x / length(along), 0, 1e-12);
  EXPECT_NEAR(axis.from.x, 0, 1e-12);
  EXPECT_NEAR(std::fabs(axis.to.y - axis.from.y), 6, 1e-9);  // from y = 0 to y = 6
}

TEST(DefaultAxis, RunsThroughAHeadInsideThePart) {
  // A regular hexagon round its head: not about the nearest edge's midpoint, which would
  // cut off a corner, but across the head, so the half toward the farthest corner folds.
  const std::vector<Vec2> hexagon{{15, 0}, {7.5, 13}, {-7.5, 13}, {-15, 0}, {-7.5, -13}, {7.5, -13}};
  const FoldAxis axis = default_axis(hexagon, {0, 0});
  EXPECT_NEAR(cross(axis.to - axis.from, Vec2{0, 0} - axis.from), 0, 1e-9);  // through the head
  const Vec2 far = farthest_point(hexagon, {0, 0});
  EXPECT_EQ(far, (Vec2{7.5, 13}));  // 15.008 away; (15, 0) is 15
  EXPECT_NEAR(dot(axis.to - axis.from, far), 0, 1e-9);  // orthogonal to the way to it
}

}  // namespace
}  // namespace orchid

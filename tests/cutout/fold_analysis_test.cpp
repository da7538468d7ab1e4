// Rules of the fold analysis as a whole: how its steps are composed (each step's own
// rules are in the tests of its file).
#include "cutout/fold_analysis.h"

#include <gtest/gtest.h>

#include <cmath>

#include "cutout_shapes.h"
#include "geometry/polyline.h"
#include "shapes.h"

namespace orchid {
namespace {

TEST(AnalyzeFolds, IsThePrunedTeddyTriangulationOfTheRing) {
  const std::vector<Vec2> ring = test::prepared(test::trefoil(), 1.0);
  const FoldAnalysis a = analyze_folds(ring, {0, 0});
  const TeddyTriangulation t = teddy_triangulation(ring);
  EXPECT_EQ(a.mesh.vertices, ring);
  EXPECT_EQ(a.mesh.triangles, t.mesh.triangles);
  EXPECT_EQ(a.classes, t.classes);
  EXPECT_EQ(a.pruned, t.pruned);
  EXPECT_EQ(a.reclassified, t.reclassified);
}

TEST(AnalyzeFolds, GivesEachAxisTwoAreasInTheAxesOrder) {
  const FoldAnalysis a = analyze_folds(test::prepared(test::h_shape(), 0.7), {0, 0});
  ASSERT_EQ(a.axes.size(), 5u);
  ASSERT_EQ(a.areas.size(), 10u);
  for (std::size_t i = 0; i < a.axes.size(); ++i) {
    EXPECT_EQ(a.areas[2 * i].axis, static_cast<int>(i));
    EXPECT_EQ(a.areas[2 * i].ring_begin, a.axes[i].a);
    EXPECT_EQ(a.areas[2 * i].ring_end, a.axes[i].b);
    EXPECT_EQ(a.areas[2 * i + 1].ring_begin, a.axes[i].b);
  }
}

TEST(AnalyzeFolds, PutsTheChainsAxesBeforeTheNecks) {
  // The H's arms and corridor first, in the order their chains were walked.
  const FoldAnalysis a = analyze_folds(test::prepared(test::h_shape(), 0.7), {0, 0});
  bool seen_neck = false;
  for (const FoldAxis& axis : a.axes) {
    if (axis.kind == FoldAxis::Kind::Narrowing) {
      seen_neck = true;
    } else {
      EXPECT_FALSE(seen_neck);
    }
  }
}

TEST(AnalyzeFolds, GivesAnOutlineWithNoConcavityTheDefaultAxisAndTheWholePart) {
  const FoldAnalysis a = analyze_folds(test::prepared(test::circle(40, 10), 1.0), {0, -20});
  ASSERT_EQ(a.axes.size(), 1u);
  EXPECT_EQ(a.axes[0].kind, FoldAxis::Kind::Default);
  ASSERT_EQ(a.areas.size(), 1u);
  EXPECT_TRUE(a.areas[0].whole);
  EXPECT_EQ(a.areas[0].triangles, a.mesh.triangles.size());
}

TEST(PickArea, OfAnAnalysisIsEmptyWhereNoAreaHoldsThePoint) {
  const FoldAnalysis a = test::analyze(test::trefoil(), 1.0);
  EXPECT_FALSE(pick_area(a, {100, 100}).has_value());
  const auto picked = pick_area(a.mesh, a.areas, {17, 0});
  ASSERT_TRUE(picked.has_value());
  EXPECT_EQ(pick_area(a, {17, 0}), picked);
}

TEST(AreaPerimeter, OfAnAnalysisIsOverItsRing) {
  const FoldAnalysis a = test::analyze(test::trefoil(), 1.0);
  for (const FoldableArea& area : a.areas) EXPECT_EQ(area_perimeter(a, area), area_perimeter(a.mesh.vertices, area));
}

TEST(AnalyzeFolds, GivesAnOvalWithTheHeadInsideTheSideTowardItsFarthestPoint) {
  // samples/cutouts/oval.json's shape, its head at the centre: the default axis runs
  // across it near x = 0, and only the half toward (18, 0) is its area.
  std::vector<Vec2> oval;
  for (int i = 0; i < 72; ++i) oval.push_back({18 * std::cos(i * M_PI / 36), 8 * std::sin(i * M_PI / 36)});
  const FoldAnalysis a = test::analyze(oval, 1.0, {0, 0});
  ASSERT_EQ(a.axes.size(), 1u);
  ASSERT_EQ(a.axes[0].kind, FoldAxis::Kind::Default);
  ASSERT_EQ(a.areas.size(), 1u);
  const FoldableArea& side = a.areas[0];
  EXPECT_FALSE(side.whole);
  EXPECT_NE(side.side, 0);
  EXPECT_NEAR(side.area, 0.5 * signed_area(a.mesh.vertices), 0.05 * signed_area(a.mesh.vertices));
  EXPECT_LT(side.triangles, a.mesh.triangles.size());
  EXPECT_TRUE(pick_area(a, {10, 0}).has_value());
  EXPECT_FALSE(pick_area(a, {-10, 0}).has_value());
}

}  // namespace
}  // namespace orchid

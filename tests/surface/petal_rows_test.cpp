#include "surface/petal_rows.h"

#include <gtest/gtest.h>

#include "base/budget.h"
#include "petal_shapes.h"
#include "surface/bspline_fit.h"
#include "surface/stroke_curve.h"

namespace orchid {
namespace {

TEST(StrokeCurve, FindsThePointAtAFractionOfItsLength) {
  const StrokeCurve s({{0, 0}, {3, 0}, {3, 0}, {3, 1}});
  EXPECT_EQ(s.length(), 4);
  EXPECT_NEAR(distance(s.at(0.5), Vec2{2, 0}), 0, 1e-12);
  EXPECT_NEAR(distance(s.at(0.875), Vec2{3, 0.5}), 0, 1e-12);
  EXPECT_EQ(s.at(-1), (Vec2{0, 0}));
  EXPECT_EQ(s.at(2), (Vec2{3, 1}));
  EXPECT_EQ(s.point_fractions(), (std::vector<double>{0, 0.75, 0.75, 1}));
  EXPECT_EQ(StrokeCurve({{1, 2}, {1, 2}}).at(0.5), (Vec2{1, 2}));  // no length
}

TEST(FitPetalRows, FollowsEachStrokeWithinItsToleranceAndNoFurther) {
  for (const test::PetalShape& shape : test::petal_shapes()) {
    const PetalRows fit = fit_petal_rows(test::kPetalAxis, shape.left, test::mirrored(shape.left), 30);
    EXPECT_NEAR(fit.width, shape.width, 0.01 * shape.width) << shape.name;  // measured at 257 fractions
    EXPECT_LE(fit.error, kPetalFitTolerance * fit.width) << shape.name;
    EXPECT_LE(fit.mesh_error, kPetalMeshTolerance * fit.width) << shape.name;
    EXPECT_EQ(fit.axis.size(), fit.left.size());
    EXPECT_EQ(fit.right.size(), fit.left.size());
    EXPECT_GE(fit.mesh_rows, 2 * (fit.left.size() - 1));
    // A check of the reported error: the stroke's points at their fractions.
    const StrokeCurve left(shape.left);
    const std::vector<double> at = left.point_fractions();
    for (std::size_t i = 0; i < at.size(); ++i)
      EXPECT_LE(distance(natural_bspline_point(fit.left, at[i]), shape.left[i]), fit.error + 1e-12) << shape.name;
  }
  // The smooth lens needs few spans; the zigzag, many.
  const auto shapes = test::petal_shapes();
  const auto spans = [](const test::PetalShape& s) {
    return fit_petal_rows(test::kPetalAxis, s.left, test::mirrored(s.left), 30).left.size() - 1;
  };
  EXPECT_LE(spans(shapes[0]), 12u);
  EXPECT_GT(spans(shapes[3]), 2 * spans(shapes[0]));
}

TEST(FitPetalRows, ExtendsEdgesThatStopShortOfTheAxisStraightToItsEnds) {
  const std::vector<Vec2> axis{{0, 4}, {0, 40}};
  const PetalRows fit = fit_petal_rows(axis, {{-2, 8}, {-9, 20}, {-1, 36}}, {{2, 8}, {9, 20}, {1, 36}}, 30);
  EXPECT_EQ(fit.left.front(), (Vec2{0, 4}));
  EXPECT_EQ(fit.right.back(), (Vec2{0, 40}));
  EXPECT_EQ(joined_to_axis({{0, 4}, {-3, 20}, {0, 40}}, axis).size(), 3u);  // already on it
}

TEST(FitPetalRows, StopsAtItsBudgetsForAStrokeOfEndlessDetail) {
  std::vector<Vec2> jagged{{0, 0}};
  for (int k = 0; k < 4000; ++k) jagged.push_back({k % 2 ? -10.0 : -6.0, 0.01 * k});
  jagged.push_back({0, 40});
  const PetalRows fit = fit_petal_rows(test::kPetalAxis, jagged, test::mirrored(jagged), 30);
  EXPECT_EQ(fit.left.size(), budget::kPetalSpans + 1);
  EXPECT_EQ(fit.mesh_rows, budget::kPetalMeshRows);
  EXPECT_GT(fit.error, kPetalFitTolerance * fit.width);
}

}  // namespace
}  // namespace orchid

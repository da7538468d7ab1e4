#include "surface/petal_rows.h"

#include <gtest/gtest.h>

#include <cmath>
#include <random>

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

// A stroke of few points is a smooth curve through them: it passes every drawn point at
// its fraction and turns little between them, with no corner at a point.
TEST(StrokeCurve, IsSmoothThroughTheFewPointsDrawn) {
  std::vector<Vec2> lens;
  for (int k = 0; k <= 6; ++k) lens.push_back({-9 * std::sin(M_PI * k / 6.0), 40 * k / 6.0});
  const StrokeCurve s(lens);
  EXPECT_GT(s.length(), 43.0);  // longer than the polyline's 42.5: round between the points
  for (std::size_t i = 0; i < lens.size(); ++i) EXPECT_NEAR(distance(s.at(s.point_fractions()[i]), lens[i]), 0, 1e-9);
  double most = 0;
  const std::vector<Vec2>& path = s.path();
  for (std::size_t i = 1; i + 1 < path.size(); ++i) {
    const Vec2 a = path[i] - path[i - 1], b = path[i + 1] - path[i];
    most = std::max(most, std::atan2(std::abs(cross(a, b)), dot(a, b)));
  }
  EXPECT_LT(most * 180 / M_PI, 2.0);  // the polyline turns 30 degrees at each point
  double farthest = 0;
  for (Vec2 p : path) farthest = std::max(farthest, -p.x);
  EXPECT_LT(farthest, 9.05);  // no overshoot past the widest point drawn
}

// A corner drawn as one (a turn past kStrokeCornerDegrees, or past kStrokeKinkDegrees
// between straight sides) stays a corner, its sides straight; a gentler turn between
// turning neighbours is smooth.
TEST(StrokeCurve, KeepsACornerDrawnAsACorner) {
  const StrokeCurve shoulders({{0, 0}, {-10, 5}, {-10, 35}, {0, 40}});  // turns 63 degrees
  for (Vec2 p : shoulders.path()) {
    if (p.y >= 5 && p.y <= 35) {
      EXPECT_NEAR(p.x, -10, 1e-9);
    }
  }
  const StrokeCurve corner({{0, 0}, {-10, 20}, {0, 40}});  // 53 degrees between straight sides
  EXPECT_NEAR(corner.length(), 2 * std::sqrt(500.0), 1e-9);
  const StrokeCurve bend({{0, 0}, {-6, 8}, {-9, 20}, {-6, 32}, {0, 40}});  // 23 and 28 degrees
  EXPECT_GT(bend.length(), 41.0);
  EXPECT_GT(bend.path().size(), 100u);
}

TEST(FitPetalRows, FollowsEachStrokeWithinItsToleranceAndNoFurther) {
  for (const test::PetalShape& shape : test::petal_shapes()) {
    const PetalRows fit = fit_petal_rows(test::kPetalAxis, shape.left, test::mirrored(shape.left), 30);
    // Measured at 257 fractions of the smooth curves through the drawn points: as wide as
    // the points, or a little wider where the curve rounds out between them.
    EXPECT_GT(fit.width, 0.98 * shape.width) << shape.name;
    EXPECT_LT(fit.width, 1.07 * shape.width) << shape.name;
    EXPECT_LE(fit.error, kPetalFitTolerance * fit.width) << shape.name;
    EXPECT_LE(fit.mesh_error, kPetalMeshTolerance * fit.width) << shape.name;
    EXPECT_EQ(fit.axis.size(), fit.left.size());
    EXPECT_EQ(fit.right.size(), fit.left.size());
    EXPECT_GE(fit.mesh_rows, fit.left.size() - 1);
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

// A zigzag edge of 24 teeth: each try comes nearer, but the budget ends first.
TEST(FitPetalRows, StopsAtItsBudgetForDetailItCannotReach) {
  std::vector<Vec2> teeth{{0, 0}};
  for (int k = 0; k <= 24; ++k) teeth.push_back({k % 2 ? -10.0 : -6.0, 4.0 + 32.0 * k / 24});
  teeth.push_back({0, 40});
  const PetalRows fit = fit_petal_rows(test::kPetalAxis, teeth, test::mirrored(teeth), 30);
  EXPECT_EQ(fit.left.size(), budget::kPetalSpans + 1);
  EXPECT_GT(fit.error, kPetalFitTolerance * fit.width);
  EXPECT_LT(fit.error, 2 * kPetalFitTolerance * fit.width);  // still near
  EXPECT_LE(fit.mesh_rows, budget::kPetalMeshRows);
}

// Pen jitter of +-0.15 mm on 2000 points of a lens 18 mm wide (0.8% of it, more than the
// tolerance): more spans only chase it, so the fit keeps few, as smooth as the lens.
TEST(FitPetalRows, SmoothsJitterRatherThanChaseIt) {
  std::mt19937 random(7);
  std::uniform_real_distribution<double> jitter(-0.15, 0.15);
  std::vector<Vec2> left{{0, 0}};
  for (int k = 1; k < 2000; ++k) {
    const double t = k / 2000.0;
    left.push_back({-9 * std::sin(M_PI * t) + jitter(random), 40 * t + jitter(random)});
  }
  left.push_back({0, 40});
  const PetalRows fit = fit_petal_rows(test::kPetalAxis, left, test::mirrored(left), 30);
  EXPECT_LE(fit.left.size() - 1, 27u);
  EXPECT_LT(fit.error, 0.6);  // the jitter's own size, not the budget's worth of rows chasing it
  EXPECT_LE(fit.mesh_rows, 60u);
}

// Teeth far finer than the budget's spans (4000 along 40 mm) are jitter to the fit too.
TEST(FitPetalRows, SmoothsTeethFinerThanItsBudget) {
  std::vector<Vec2> jagged{{0, 0}};
  for (int k = 0; k < 4000; ++k) jagged.push_back({k % 2 ? -10.0 : -6.0, 0.01 * k});
  jagged.push_back({0, 40});
  const PetalRows fit = fit_petal_rows(test::kPetalAxis, jagged, test::mirrored(jagged), 30);
  EXPECT_LT(fit.left.size() - 1, budget::kPetalSpans);
  EXPECT_LT(fit.mesh_rows, budget::kPetalMeshRows);
}

}  // namespace
}  // namespace orchid

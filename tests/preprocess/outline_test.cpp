#include "preprocess/outline.h"

#include <gtest/gtest.h>

#include <cmath>

#include "cgal/ring_is_simple.h"
#include "geometry/polyline.h"
#include "shapes.h"

namespace orchid {
namespace {

TEST(PrepareOutline, OrientsAClockwiseOutlineCounterClockwise) {
  auto cw = test::rectangle(10, 5);
  std::reverse(cw.begin(), cw.end());
  auto result = prepare_outline(cw, 1.0);
  ASSERT_TRUE(std::holds_alternative<PreparedOutline>(result));
  const auto& out = std::get<PreparedOutline>(result);
  EXPECT_TRUE(out.reversed);
  EXPECT_NEAR(signed_area(out.ring), 50, 1e-9);
}

TEST(PrepareOutline, ResamplesAJitteryStrokeToEqualSpacingAndSmoothsIt) {
  // A hand-drawn circle: 4000 points with 0.01 mm of zigzag.
  auto ring = test::circle(4000, 10);
  for (std::size_t i = 0; i < ring.size(); ++i) ring[i] = ring[i] * (1 + ((i % 2) ? 0.001 : -0.001));
  auto result = prepare_outline(ring, 1.0);
  ASSERT_TRUE(std::holds_alternative<PreparedOutline>(result));
  const auto& out = std::get<PreparedOutline>(result).ring;
  EXPECT_NEAR(double(out.size()), 2 * M_PI * 10, 2);
  for (std::size_t i = 0; i < out.size(); ++i) {
    EXPECT_NEAR(distance(out[i], out[(i + 1) % out.size()]), 1.0, 0.05);
    EXPECT_NEAR(length(out[i]), 10, 0.1);
  }
}

TEST(PrepareOutline, RefusesFewerThanThreeDistinctPoints) {
  auto r = prepare_outline({{0, 0}, {1, 1}, {1, 1}, {0, 0}}, 1.0);
  ASSERT_TRUE(std::holds_alternative<OutlineProblem>(r));
  EXPECT_EQ(std::get<OutlineProblem>(r).kind, OutlineProblem::Kind::TooFewPoints);
}

TEST(PrepareOutline, RefusesAZeroAreaOutline) {
  auto r = prepare_outline({{0, 0}, {1, 1}, {2, 2}, {3, 3}}, 1.0);
  ASSERT_TRUE(std::holds_alternative<OutlineProblem>(r));
  EXPECT_EQ(std::get<OutlineProblem>(r).kind, OutlineProblem::Kind::ZeroArea);
}

TEST(PrepareOutline, SaysWhereASelfCrossingOutlineCrosses) {
  // A figure eight drawn with a repeated point, so indices must map back to the input.
  const std::vector<Vec2> eight{{0, 0}, {0, 0}, {4, 4}, {4, 0}, {0, 4}};
  auto r = prepare_outline(eight, 1.0);
  ASSERT_TRUE(std::holds_alternative<OutlineProblem>(r));
  const auto& p = std::get<OutlineProblem>(r);
  EXPECT_EQ(p.kind, OutlineProblem::Kind::SelfCrossing);
  EXPECT_EQ(p.point, 0u);
  EXPECT_EQ(p.other_point, 3u);
  EXPECT_NEAR(p.where.x, 2, 1e-12);
  EXPECT_NEAR(p.where.y, 2, 1e-12);
  EXPECT_NE(p.message.find("(2, 2)"), std::string::npos) << p.message;
}

TEST(PrepareOutline, KeepsANarrowNeckOpen) {
  // A neck 0.02 wide, far under the simplification tolerance of a 1.0 spacing.
  std::vector<Vec2> ring{{0, 0}, {10, 0}, {10, 4.99}, {5, 4.99}, {5, 5.01}, {10, 5.01}, {10, 10}, {0, 10}};
  auto r = prepare_outline(ring, 1.0);
  ASSERT_TRUE(std::holds_alternative<PreparedOutline>(r));
  EXPECT_TRUE(ring_is_simple(std::get<PreparedOutline>(r).ring));
}

TEST(PrepareOutline, KeepsAShapeSmallerThanItsSpacing) {
  // Found by the fuzzer: a 4-point sliver with a spacing longer than itself was
  // resampled to 2 points, which CGAL then refused.
  const std::vector<Vec2> sliver{{2.0, -3.46}, {2.83, -2.83}, {3.46, -2.0}, {3.86, -1.04}};
  auto r = prepare_outline(sliver, 5.5);
  ASSERT_TRUE(std::holds_alternative<PreparedOutline>(r));
  const auto& ring = std::get<PreparedOutline>(r).ring;
  EXPECT_GE(ring.size(), 16u);
  EXPECT_TRUE(ring_is_simple(ring));
  EXPECT_NEAR(signed_area(ring), signed_area(sliver), 0.02 * signed_area(sliver));
}

TEST(PrepareOutline, KeepsTheAreaOfACircleWhateverTheDetail) {
  const auto circle = test::circle(100, 10);
  for (double detail : {0.5, 5.0, 50.0, 2e7}) {
    auto r = prepare_outline(circle, detail);
    ASSERT_TRUE(std::holds_alternative<PreparedOutline>(r));
    EXPECT_NEAR(signed_area(std::get<PreparedOutline>(r).ring), signed_area(circle), 0.03 * signed_area(circle))
        << "detail " << detail;
  }
}

TEST(DefaultSpacing, KeepsAJaggedOutlineInShape) {
  // A comb: a long perimeter around a small area.
  std::vector<Vec2> comb{{0, 0}};
  for (int i = 0; i < 200; ++i) {
    comb.push_back({i + 0.25, 10});
    comb.push_back({i + 0.5, 10});
    comb.push_back({i + 0.75, 1});
    comb.push_back({i + 1.0, 1});
  }
  comb.push_back({200, 0});
  const double spacing = default_spacing(comb);
  auto r = prepare_outline(comb, spacing);
  ASSERT_TRUE(std::holds_alternative<PreparedOutline>(r));
  const double area = std::fabs(signed_area(comb));  // the comb is drawn clockwise
  EXPECT_NEAR(signed_area(std::get<PreparedOutline>(r).ring), area, 0.05 * area);
}

}  // namespace
}  // namespace orchid

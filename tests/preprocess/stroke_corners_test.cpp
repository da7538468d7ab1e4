#include "preprocess/stroke_corners.h"

#include <gtest/gtest.h>

#include <cmath>

#include "shapes.h"

namespace orchid {
namespace {

TEST(StrokeCorners, FindsASquaresFourCornersAndNothingElse) {
  // 400 points evenly round a 10 x 10 square, 0.1 apart: corners at 0, 100, 200, 300.
  std::vector<Vec2> ring;
  for (int side = 0; side < 4; ++side)
    for (int k = 0; k < 100; ++k) {
      const double t = k / 10.0;
      const Vec2 p[4] = {{t, 0}, {10, t}, {10 - t, 10}, {0, 10 - t}};
      ring.push_back(p[side]);
    }
  const auto corners = stroke_corners(ring, 5);
  ASSERT_EQ(corners.size(), 4u);
  for (std::size_t i = 0; i < 4; ++i) EXPECT_EQ(corners[i], 100 * i);
}

TEST(StrokeCorners, AJitteryLineTurnsAtEveryVertexButHasNoCornerOverAWindow) {
  // A zigzag of 0.05 at 0.1 spacing turns 90 degrees at every vertex, one of a few
  // degrees over 20 samples; a circle of radius 10 sampled 0.1 apart has no corner.
  std::vector<Vec2> ring = test::circle(628, 10);
  for (std::size_t i = 0; i < ring.size(); ++i) ring[i] = ring[i] * (1 + ((i % 2) ? 0.005 : -0.005));
  EXPECT_GT(turn_over_window(ring, 7, 1), 30 * M_PI / 180);
  EXPECT_TRUE(stroke_corners(ring, 20).empty());
}

TEST(StrokeCorners, ARingTooShortForTheWindowHasNone) {
  EXPECT_TRUE(stroke_corners(test::rectangle(1, 1), 2).empty());
}

}  // namespace
}  // namespace orchid

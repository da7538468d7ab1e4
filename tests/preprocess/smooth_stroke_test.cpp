#include "preprocess/smooth_stroke.h"

#include <gtest/gtest.h>

#include <cmath>

#include "geometry/polyline.h"
#include "shapes.h"

namespace orchid {
namespace {

TEST(SmoothStroke, LeavesAStrokeDrawnWithFewPointsExactlyAsDrawn) {
  for (const auto& shape : {test::mitten(), test::star(), test::circle(100, 10)}) {
    const SmoothedStroke s = smooth_stroke(shape, 0.8);
    EXPECT_FALSE(s.smoothed);
    ASSERT_EQ(s.ring.size(), shape.size());
    for (std::size_t i = 0; i < shape.size(); ++i) {
      EXPECT_EQ(s.ring[i], shape[i]);
      EXPECT_EQ(s.source[i], i);
    }
  }
}

TEST(SmoothStroke, SmoothsATabletsJitteryCircleOntoTheCircle) {
  // The tablet: 2000 points round a circle of radius 10, +-0.15 of noise.
  const auto stroke = test::jittery(test::circle(400, 10), 2000, 0.15, 1);
  const SmoothedStroke s = smooth_stroke(stroke, 0.65);
  EXPECT_TRUE(s.smoothed);
  double worst = 0;
  for (Vec2 p : s.ring) worst = std::max(worst, std::fabs(length(p) - 10));
  EXPECT_LT(worst, 0.06);  // the raw stroke is off by up to 0.15
  EXPECT_NEAR(perimeter(s.ring), 2 * M_PI * 10, 0.3);
  EXPECT_GT(perimeter(stroke), 2 * perimeter(s.ring));  // jitter doubled its length
  ASSERT_EQ(s.source.size(), s.ring.size());
  for (std::size_t i = 1; i < s.source.size(); ++i) EXPECT_LE(s.source[i - 1], s.source[i]);
}

TEST(SmoothStroke, KeepsADrawnSquaresCornersSharp) {
  const auto stroke = test::jittery(test::rectangle(20, 20), 2000, 0.1, 2);
  const SmoothedStroke s = smooth_stroke(stroke, 1.0);
  ASSERT_TRUE(s.smoothed);
  for (Vec2 corner : std::vector<Vec2>{{0, 0}, {20, 0}, {20, 20}, {0, 20}}) {
    double nearest = INFINITY;
    for (Vec2 p : s.ring) nearest = std::min(nearest, distance(p, corner));
    EXPECT_LT(nearest, 0.2) << corner.x << ", " << corner.y;  // a Gaussian alone would cut it by ~0.4
  }
}

TEST(SmoothStroke, IsDeterministic) {
  const auto stroke = test::jittery(test::mitten(), 5000, 0.4, 3);
  EXPECT_EQ(smooth_stroke(stroke, 0.8).ring, smooth_stroke(stroke, 0.8).ring);
}

}  // namespace
}  // namespace orchid

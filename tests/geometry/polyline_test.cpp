#include "geometry/polyline.h"

#include <gtest/gtest.h>

#include <cmath>

#include "shapes.h"

namespace orchid {
namespace {

TEST(SignedArea, IsPositiveCounterClockwiseAndNegativeClockwise) {
  auto r = test::rectangle(4, 3);
  EXPECT_DOUBLE_EQ(signed_area(r), 12);
  std::reverse(r.begin(), r.end());
  EXPECT_DOUBLE_EQ(signed_area(r), -12);
}

TEST(SignedArea, StaysAccurateFarFromTheOrigin) {
  EXPECT_NEAR(signed_area(test::rectangle(1e-3, 1e-3, {1e6, 1e6})), 1e-6, 1e-12);
}

TEST(RemoveRepeatedPoints, DropsRepeatsAndAClosingPointAndKeepsOriginalIndices) {
  std::vector<Vec2> ring{{0, 0}, {0, 0}, {1, 0}, {1, 1}, {1, 1}, {0, 0}};
  const auto kept = remove_repeated_points(ring);
  EXPECT_EQ(ring.size(), 3u);
  EXPECT_EQ(kept, (std::vector<std::size_t>{0, 2, 3}));
}

TEST(DouglasPeucker, DropsCollinearPointsAndKeepsCorners) {
  std::vector<Vec2> ring;
  for (int i = 0; i < 10; ++i) ring.push_back({double(i), 0});
  for (int i = 0; i < 10; ++i) ring.push_back({10, double(i)});
  for (int i = 0; i < 10; ++i) ring.push_back({10 - double(i), 10});
  for (int i = 0; i < 10; ++i) ring.push_back({0, 10 - double(i)});
  const auto kept = douglas_peucker_ring(ring, 0.01);
  EXPECT_EQ(kept, (std::vector<std::size_t>{0, 10, 20, 30}));
}

TEST(DouglasPeucker, KeepsEveryPointFartherThanTheTolerance) {
  const auto ring = test::wavy(2000, 20, 0.2, 7);
  const double tolerance = 0.05;
  const auto kept = douglas_peucker_ring(ring, tolerance);
  EXPECT_LT(kept.size(), ring.size() / 2);
  std::vector<Vec2> simplified;
  for (auto i : kept) simplified.push_back(ring[i]);
  for (const Vec2& p : ring) {
    double d = INFINITY;
    for (std::size_t i = 0; i < simplified.size(); ++i)
      d = std::min(d, distance_to_segment(p, simplified[i], simplified[(i + 1) % simplified.size()]));
    ASSERT_LE(d, tolerance + 1e-12);
  }
}

TEST(ResampleRing, SpacesPointsEquallyAndKeepsCorners) {
  const auto ring = resample_ring(test::rectangle(10, 4), 1.0);
  EXPECT_EQ(ring.size(), 28u);  // 10 + 4 + 10 + 4 unit pieces
  for (std::size_t i = 0; i < ring.size(); ++i)
    EXPECT_NEAR(distance(ring[i], ring[(i + 1) % ring.size()]), 1.0, 1e-12) << i;
  EXPECT_EQ(ring[0], (Vec2{0, 0}));
  EXPECT_EQ(ring[10], (Vec2{10, 0}));
  EXPECT_EQ(ring[14], (Vec2{10, 4}));
  EXPECT_EQ(ring[24], (Vec2{0, 4}));
}

TEST(ResampleRing, ASmoothRingGetsPerimeterOverSpacingPoints) {
  const auto dense = test::circle(5000, 10);
  const auto ring = resample_ring(dense, 0.5);
  EXPECT_NEAR(double(ring.size()), 2 * M_PI * 10 / 0.5, 1.0);
  double lo = INFINITY, hi = 0;
  for (std::size_t i = 0; i < ring.size(); ++i) {
    const double d = distance(ring[i], ring[(i + 1) % ring.size()]);
    lo = std::min(lo, d), hi = std::max(hi, d);
  }
  EXPECT_GT(lo / hi, 0.99);
}

TEST(PointInRing, TellsInsideFromOutsideOfAConcaveRing) {
  const std::vector<Vec2> u{{0, 0}, {3, 0}, {3, 3}, {2, 3}, {2, 1}, {1, 1}, {1, 3}, {0, 3}};
  EXPECT_TRUE(point_in_ring(u, {0.5, 2}));
  EXPECT_FALSE(point_in_ring(u, {1.5, 2}));
  EXPECT_TRUE(point_in_ring(u, {1.5, 0.5}));
  EXPECT_FALSE(point_in_ring(u, {4, 0.5}));
}

TEST(NearestPointOnRing, ProjectsOntoTheNearestEdge) {
  const auto r = test::rectangle(4, 2);
  EXPECT_EQ(nearest_point_on_ring(r, {2, -5}), (Vec2{2, 0}));
  EXPECT_EQ(nearest_point_on_ring(r, {9, 9}), (Vec2{4, 2}));
}

}  // namespace
}  // namespace orchid

// Rules of the bucket grid of segments: exact answers whatever its cells, its cells'
// order, and its budgets.
#include "geometry/segment_grid.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <random>

#include "geometry/polyline.h"

namespace orchid {
namespace {

std::vector<Segment> random_segments(std::size_t count, double reach, std::mt19937& rng) {
  std::uniform_real_distribution<double> at(0, 20), step(-reach, reach);
  std::vector<Segment> out;
  for (std::size_t i = 0; i < count; ++i) {
    const Vec2 a{at(rng), at(rng)};
    out.push_back({a, a + Vec2{step(rng), step(rng)}});
  }
  return out;
}

double brute_distance(const std::vector<Segment>& segments, Vec2 p) {
  double best = INFINITY;
  for (const Segment& s : segments) best = std::min(best, distance_to_segment(p, s.a, s.b));
  return best;
}

TEST(SegmentGrid, GivesExactlyTheNearestSegmentsDistanceInsideAndOutsideItsBox) {
  std::mt19937 rng(3);
  std::uniform_real_distribution<double> anywhere(-10, 30);
  for (double cell : {0.0, 0.1, 1.0, 50.0}) {
    const std::vector<Segment> segments = random_segments(300, 1.5, rng);
    const SegmentGrid grid(segments, {}, cell);
    for (int i = 0; i < 400; ++i) {
      const Vec2 p{anywhere(rng), anywhere(rng)};
      EXPECT_EQ(grid.distance(p), brute_distance(segments, p)) << "cell " << cell << " at " << p.x << ", " << p.y;
    }
  }
}

TEST(SegmentGrid, TellsWhetherASegmentIsNearerThanARadiusAsDistanceDoes) {
  std::mt19937 rng(5);
  std::uniform_real_distribution<double> anywhere(-5, 25);
  const std::vector<Segment> segments = random_segments(200, 0.5, rng);
  const SegmentGrid grid(segments, {}, 0.7);
  for (int i = 0; i < 300; ++i) {
    const Vec2 p{anywhere(rng), anywhere(rng)};
    const double d = brute_distance(segments, p);
    for (double r : {0.0, 0.3, 0.7, 2.0, 9.0, d, std::nextafter(d, INFINITY)})
      EXPECT_EQ(grid.any_within(p, r), d < r) << "r " << r;
  }
}

TEST(SegmentGrid, HasNothingNearWhenItHasNoSegment) {
  const SegmentGrid grid({}, {}, 1.0);
  EXPECT_EQ(grid.distance({1, 2}), INFINITY);
  EXPECT_FALSE(grid.any_within({1, 2}, 1e9));
}

TEST(SegmentGrid, MeasuresAPointSegmentAsAPoint) {
  const SegmentGrid grid(std::vector<Segment>{{{3, 4}, {3, 4}}});
  EXPECT_EQ(grid.distance({0, 0}), 5);
}

TEST(SegmentGrid, FilesEverySegmentInEachCellItsBoxMeetsInIncreasingOrder) {
  // Box [0, 3] x [0, 2] with cells 1 wide: 4 x 3 cells, row-major from the bottom left.
  Box2 box;
  box.add({0, 0}), box.add({3, 2});
  const std::vector<Segment> segments{{{0.5, 0.5}, {2.5, 0.5}}, {{3, 2}, {3, 2}}, {{1.5, 0.2}, {1.5, 1.2}}};
  const SegmentGrid grid(segments, box, 1.0);
  ASSERT_EQ(grid.cell_side(), 1.0);
  ASSERT_EQ(grid.cell_count(), 12u);
  auto items = [&](std::size_t c) { return std::vector<std::uint32_t>(grid.cell(c).begin(), grid.cell(c).end()); };
  EXPECT_EQ(items(0), (std::vector<std::uint32_t>{0}));
  EXPECT_EQ(items(1), (std::vector<std::uint32_t>{0, 2}));
  EXPECT_EQ(items(2), (std::vector<std::uint32_t>{0}));
  EXPECT_EQ(items(3), (std::vector<std::uint32_t>{}));
  EXPECT_EQ(items(4 + 1), (std::vector<std::uint32_t>{2}));  // row 1, column 1
  EXPECT_EQ(items(11), (std::vector<std::uint32_t>{1}));     // the top right cell
  std::size_t filed = 0;
  for (std::size_t c = 0; c < grid.cell_count(); ++c) filed += grid.cell(c).size();
  EXPECT_EQ(filed, 3u + 1u + 2u);
}

TEST(SegmentGrid, FilesTwoSegmentsThatMeetInACommonCell) {
  std::mt19937 rng(11);
  const std::vector<Segment> segments = random_segments(120, 6, rng);
  const SegmentGrid grid(segments, {}, 0.5);
  std::vector<std::vector<char>> together(segments.size(), std::vector<char>(segments.size(), 0));
  for (std::size_t c = 0; c < grid.cell_count(); ++c)
    for (std::uint32_t i : grid.cell(c))
      for (std::uint32_t j : grid.cell(c)) together[i][j] = 1;
  for (std::size_t i = 0; i < segments.size(); ++i)
    for (std::size_t j = i + 1; j < segments.size(); ++j) {
      // Segments that cross: each one's ends on either side of the other's line.
      const Segment &s = segments[i], &t = segments[j];
      const double d1 = cross(s.b - s.a, t.a - s.a), d2 = cross(s.b - s.a, t.b - s.a);
      const double d3 = cross(t.b - t.a, s.a - t.a), d4 = cross(t.b - t.a, s.b - t.a);
      if (d1 * d2 < 0 && d3 * d4 < 0) {
        EXPECT_TRUE(together[i][j]) << i << " and " << j;
      }
    }
}

TEST(SegmentGrid, CoarsensItsCellsToKeepWithinItsBudgets) {
  // A thousand short segments and a few long ones across the box, asked for tiny cells.
  std::mt19937 rng(13);
  std::vector<Segment> segments = random_segments(1000, 0.01, rng);
  for (int i = 0; i < 10; ++i) segments.push_back({{0, 0.5 * i}, {20, 20 - 0.5 * i}});
  const SegmentGrid grid(segments, {}, 1e-6);
  EXPECT_LE(grid.cell_count(), 4 * segments.size());
  std::size_t filed = 0;
  for (std::size_t c = 0; c < grid.cell_count(); ++c) filed += grid.cell(c).size();
  EXPECT_LE(filed, 8 * segments.size());
  EXPECT_GT(grid.cell_side(), 1e-6);
  EXPECT_EQ(grid.distance({10, 3}), brute_distance(segments, {10, 3}));
}

TEST(SegmentGrid, KeepsTheCellSideAskedForWhenItFitsTheBudgets) {
  std::mt19937 rng(17);
  const SegmentGrid grid(random_segments(400, 0.5, rng), {}, 2.0);
  EXPECT_EQ(grid.cell_side(), 2.0);
}

}  // namespace
}  // namespace orchid

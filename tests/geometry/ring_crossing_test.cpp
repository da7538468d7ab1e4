#include "geometry/ring_crossing.h"

#include <gtest/gtest.h>

#include "shapes.h"

namespace orchid {
namespace {

TEST(FindRingCrossing, FindsNothingInASimpleRing) {
  EXPECT_FALSE(find_ring_crossing(test::wavy(10000, 20, 0.3, 9)).has_value());
  EXPECT_FALSE(find_ring_crossing(test::dumbbell(0.5)).has_value());
}

TEST(FindRingCrossing, FindsTheCrossingOfABowTie) {
  // 0 -> 1 crosses 2 -> 3 at (1, 1).
  const std::vector<Vec2> bow{{0, 0}, {2, 2}, {2, 0}, {0, 2}};
  const auto c = find_ring_crossing(bow);
  ASSERT_TRUE(c.has_value());
  EXPECT_EQ(c->edge_a, 0u);
  EXPECT_EQ(c->edge_b, 2u);
  EXPECT_NEAR(c->where.x, 1, 1e-12);
  EXPECT_NEAR(c->where.y, 1, 1e-12);
}

TEST(FindRingCrossing, FindsATouchingVertex) {
  // Point 4 touches edge 1 -> 2 from inside.
  const std::vector<Vec2> touch{{0, 0}, {4, 0}, {4, 4}, {2, 4}, {4, 2}, {0, 4}};
  const auto c = find_ring_crossing(touch);
  ASSERT_TRUE(c.has_value());
  EXPECT_EQ(c->where, (Vec2{4, 2}));
}

TEST(FindRingCrossing, FindsASpikeThatDoublesBack) {
  const std::vector<Vec2> spike{{0, 0}, {4, 0}, {4, 4}, {6, 4}, {3, 4}, {0, 4}};
  EXPECT_TRUE(find_ring_crossing(spike).has_value());
}

TEST(FindRingCrossing, FindsACrossingAmongLongAndShortEdges) {
  auto ring = test::circle(2000, 10);
  ring.push_back({-20, 0});  // a long edge back across the circle
  ring.push_back({20, 0.5});
  EXPECT_TRUE(find_ring_crossing(ring).has_value());
}

}  // namespace
}  // namespace orchid

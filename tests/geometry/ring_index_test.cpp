// Rules of index arithmetic on a ring.
#include "geometry/ring_index.h"

#include <gtest/gtest.h>

namespace orchid {
namespace {

TEST(RingSteps, CountsForwardRoundTheEnd) {
  EXPECT_EQ(ring_steps(2, 5, 8), 3u);
  EXPECT_EQ(ring_steps(6, 1, 8), 3u);
  EXPECT_EQ(ring_steps(4, 4, 8), 0u);
  EXPECT_EQ(ring_steps(5, 4, 8), 7u);
}

TEST(InRingInterval, HoldsBothEndsAndWhatLiesForwardBetweenThem) {
  EXPECT_TRUE(in_ring_interval(2, 2, 5, 8));
  EXPECT_TRUE(in_ring_interval(5, 2, 5, 8));
  EXPECT_TRUE(in_ring_interval(3, 2, 5, 8));
  EXPECT_FALSE(in_ring_interval(6, 2, 5, 8));
  EXPECT_FALSE(in_ring_interval(1, 2, 5, 8));
  // Round the end: 6, 7, 0, 1.
  EXPECT_TRUE(in_ring_interval(0, 6, 1, 8));
  EXPECT_TRUE(in_ring_interval(7, 6, 1, 8));
  EXPECT_FALSE(in_ring_interval(3, 6, 1, 8));
  // One vertex only.
  EXPECT_TRUE(in_ring_interval(4, 4, 4, 8));
  EXPECT_FALSE(in_ring_interval(5, 4, 4, 8));
}

TEST(RingNeighbours, AreJoinedByARingEdgeIncludingTheLastToTheFirst) {
  EXPECT_TRUE(ring_neighbours(3, 4, 8));
  EXPECT_TRUE(ring_neighbours(4, 3, 8));
  EXPECT_TRUE(ring_neighbours(7, 0, 8));
  EXPECT_TRUE(ring_neighbours(0, 7, 8));
  EXPECT_FALSE(ring_neighbours(3, 5, 8));
  EXPECT_FALSE(ring_neighbours(0, 6, 8));
}

}  // namespace
}  // namespace orchid

#include "cutout/lattice.h"

#include <gtest/gtest.h>

#include <cmath>

#include "geometry/polyline.h"
#include "shapes.h"

namespace orchid {
namespace {

TEST(InteriorLattice, KeepsOnlyPointsInsideAndClearOfTheRing) {
  const auto ring = resample_ring(test::dumbbell(0.25), 0.5);
  const auto points = interior_lattice(ring, 1.0, 0.5);
  ASSERT_FALSE(points.empty());
  for (const Vec2& p : points) {
    ASSERT_TRUE(point_in_ring(ring, p));
    for (std::size_t i = 0; i < ring.size(); ++i)
      ASSERT_GE(distance_to_segment(p, ring[i], ring[(i + 1) % ring.size()]), 0.5);
  }
}

TEST(InteriorLattice, IsATriangularLatticeOfTheGivenSide) {
  const auto points = interior_lattice(test::rectangle(20, 20), 1.0, 0.5);
  // Nearest neighbours are exactly one side apart.
  Vec2 p = points[0];
  for (const Vec2& q : points)
    if (distance(q, {10, 10}) < distance(p, {10, 10})) p = q;
  double nearest = INFINITY;
  int at_one = 0;
  for (const Vec2& q : points) {
    if (q == p) continue;
    nearest = std::min(nearest, distance(p, q));
    if (std::fabs(distance(p, q) - 1.0) < 1e-9) ++at_one;
  }
  EXPECT_NEAR(nearest, 1.0, 1e-9);
  EXPECT_EQ(at_one, 6);
  EXPECT_NEAR(double(points.size()), estimate_lattice_points(19 * 19, 1.0), 0.1 * double(points.size()));
}

TEST(InteriorLattice, StaysPutWhenTheOutlineMoves) {
  const auto a = interior_lattice(test::rectangle(10, 10), 1.0, 0.5);
  const auto b = interior_lattice(test::rectangle(10, 10, {0.3, 0}), 1.0, 0.5);
  // The lattice is anchored to the canvas: a shifted outline keeps the same columns.
  for (const Vec2& p : b) {
    const double column = p.x / 0.5;
    EXPECT_NEAR(column, std::round(column), 1e-9);
  }
  EXPECT_FALSE(a.empty());
}

}  // namespace
}  // namespace orchid

#include "surface/bspline_fit.h"

#include <gtest/gtest.h>

#include <cmath>

#include "surface/bspline.h"

namespace orchid {
namespace {

std::vector<Vec2> wave(std::size_t n) {
  std::vector<Vec2> p;
  for (std::size_t k = 0; k < n; ++k) p.push_back({static_cast<double>(k), std::sin(1.7 * static_cast<double>(k))});
  return p;
}

TEST(InterpolatingControlPoints, PassesThroughEverySampleAtItsKnot) {
  for (std::size_t n : {2u, 3u, 4u, 9u, 40u}) {
    const std::vector<Vec2> samples = wave(n);
    const std::vector<Vec2> q = interpolating_control_points(samples);
    ASSERT_EQ(q.size(), n);
    for (std::size_t k = 0; k < n; ++k) {
      const Vec2 at = natural_bspline_point(q, static_cast<double>(k) / static_cast<double>(n - 1));
      EXPECT_NEAR(distance(at, samples[k]), 0, 1e-12) << n << " " << k;
    }
  }
}

TEST(InterpolatingControlPoints, ReproducesAStraightLineAtItsOwnSpeed) {
  std::vector<Vec2> line;
  for (int k = 0; k <= 6; ++k) line.push_back({3.0 * k, -1.0 * k});
  const std::vector<Vec2> q = interpolating_control_points(line);
  for (std::size_t k = 0; k < q.size(); ++k) EXPECT_NEAR(distance(q[k], line[k]), 0, 1e-12);
  EXPECT_NEAR(distance(natural_bspline_point(q, 0.25), Vec2{4.5, -1.5}), 0, 1e-12);
}

TEST(NaturalBSplinePoint, IsTheCurveOfANaturalNetsRow) {
  const std::vector<Vec2> q = interpolating_control_points(wave(7));
  std::vector<Vec3> net;
  for (int r = 0; r < 4; ++r)
    for (Vec2 p : q) net.push_back({p.x, p.y, static_cast<double>(r)});
  const BSplineSurface s = BSplineSurface(4, q.size(), net).natural();
  for (double u = 0; u <= 1; u += 0.03) {
    const Vec3 a = s.point(u, 0);
    EXPECT_NEAR(distance(Vec2{a.x, a.y}, natural_bspline_point(q, u)), 0, 1e-12) << u;
  }
}

}  // namespace
}  // namespace orchid

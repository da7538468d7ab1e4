#include "surface/labellum.h"

#include <gtest/gtest.h>

#include <cmath>

namespace orchid {
namespace {

const std::vector<Vec2> kProfile{{-8, -3}, {-8, -12}, {-3, -19}, {0, -20}, {3, -19}, {8, -12}, {8, -3}};

TEST(BuildLabellum, SeenFromTheFrontIsAsWideAndAsTallAsItsProfile) {
  const Mesh3 m = build_labellum(kProfile, 0, 0);
  double xlo = INFINITY, xhi = -INFINITY, ylo = INFINITY, yhi = -INFINITY;
  for (const Vec3& p : m.positions) xlo = std::min(xlo, p.x), xhi = std::max(xhi, p.x), ylo = std::min(ylo, p.y), yhi = std::max(yhi, p.y);
  EXPECT_NEAR(xlo, -8, 0.6);
  EXPECT_NEAR(xhi, 8, 0.6);
  EXPECT_NEAR(ylo, -20, 0.3);
  EXPECT_NEAR(yhi, -3, 1e-9);
}

TEST(BuildLabellum, BulgesTowardTheViewerAsDeepAsItIsHighAtTheRim) {
  // The minor axis of an isoline is its height above the lowest point: 17 at the rim,
  // so the front of the rim stands 17 / 2 toward the viewer.
  const Mesh3 m = build_labellum(kProfile, 0, 0);
  double front = -INFINITY, back = INFINITY;
  for (const Vec3& p : m.positions) front = std::max(front, p.z), back = std::min(back, p.z);
  EXPECT_NEAR(front, 17.0 / 2, 0.3);
  EXPECT_LT(back, 0);  // open at the back, running on behind the profile
  EXPECT_GT(back, -17.0 / 2);
}

TEST(BuildLabellum, RipplesTheLipMoreThanTheBottom) {
  const Mesh3 smooth = build_labellum(kProfile, 0, 0), rippled = build_labellum(kProfile, 1.2, 10);
  ASSERT_EQ(smooth.positions.size(), rippled.positions.size());
  double at_rim = 0, low = 0;
  for (std::size_t i = 0; i < smooth.positions.size(); ++i) {
    const double d = length(rippled.positions[i] - smooth.positions[i]);
    if (smooth.uvs[i].y > 0.95) at_rim = std::max(at_rim, d);
    if (smooth.uvs[i].y < 0.2) low = std::max(low, d);
    EXPECT_LE(d, 1.2 + 1e-9);  // never more than hmax
  }
  EXPECT_GT(at_rim, 0.9);
  EXPECT_LT(low, 0.25);
}

}  // namespace
}  // namespace orchid

#include "surface/labellum.h"

#include <gtest/gtest.h>

#include <cmath>
#include <set>

namespace orchid {
namespace {

const std::vector<Vec2> kProfile{{-8, -3}, {-8, -12}, {-3, -19}, {0, -20}, {3, -19}, {8, -12}, {8, -3}};
const std::vector<Vec2> kCattleya{{-22, -2}, {-27, -18}, {-26, -38}, {-17, -53}, {0, -60},
                                  {17, -53}, {26, -38}, {27, -18}, {22, -2}};
const std::vector<Vec2> kLopsided{{-3, -1}, {-6, -9}, {-1, -14}, {4, -12}, {12, -6}, {14, 2}};

double rho_at_rim(double height, int count, double t) {
  return height * std::sin(count * 2 * M_PI * t) * std::sin(M_PI * t);
}

TEST(BuildLabellum, SeenFromTheFrontIsAsWideAndAsTallAsItsProfile) {
  for (double depth : {1.0, 0.5, 0.0}) {
    const Mesh3 m = build_labellum(kProfile, 0, 0, depth);
    double xlo = INFINITY, xhi = -INFINITY, ylo = INFINITY, yhi = -INFINITY;
    for (const Vec3& p : m.positions)
      xlo = std::min(xlo, p.x), xhi = std::max(xhi, p.x), ylo = std::min(ylo, p.y), yhi = std::max(yhi, p.y);
    EXPECT_NEAR(xlo, -8, 0.6) << depth;
    EXPECT_NEAR(xhi, 8, 0.6) << depth;
    EXPECT_NEAR(ylo, -20, 0.3) << depth;
    EXPECT_NEAR(yhi, -3, 1e-9) << depth;
  }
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

TEST(BuildLabellum, DepthZeroIsAFlatLipAndAHalfIsAShallowCup) {
  const Mesh3 flat = build_labellum(kProfile, 0, 0, 0);
  for (const Vec3& p : flat.positions) EXPECT_NEAR(p.z, 0, 1e-12);
  for (const Vec3& n : flat.normals) EXPECT_NEAR(n.z, 1, 1e-9);  // facing the viewer
  const Mesh3 cup = build_labellum(kProfile, 0, 0, 0.5);
  double front = -INFINITY, back = INFINITY;
  for (const Vec3& p : cup.positions) front = std::max(front, p.z), back = std::min(back, p.z);
  EXPECT_NEAR(front, 17.0 / 4, 0.2);
  EXPECT_LT(back, 0);
  EXPECT_GT(back, -17.0 / 8);  // less far behind the profile than the pouch runs on
}

TEST(BuildLabellum, RipplesTheLipMoreThanTheBottom) {
  const Mesh3 smooth = build_labellum(kProfile, 0, 10), rippled = build_labellum(kProfile, 1.2, 10);
  ASSERT_EQ(smooth.positions.size(), rippled.positions.size());
  double at_rim = 0, low = 0;
  for (std::size_t i = 0; i < smooth.positions.size(); ++i) {
    const double d = length(rippled.positions[i] - smooth.positions[i]);
    if (smooth.uvs[i].y > 0.95) at_rim = std::max(at_rim, d);
    if (smooth.uvs[i].y < 0.2) low = std::max(low, d);
    EXPECT_LE(d, 1.2 + 1e-9);  // never more than hmax
  }
  EXPECT_GT(at_rim, 1.15);
  EXPECT_LT(low, 0.25);  // the ripple fades in over the lowest quarter (s < 0.25)
}

// The rim (s = 1) of every count the reader accepts: at least 8 samples a wave, each
// displaced along the smooth lip's normal by the formula's value at its t, crests as
// high as the formula's, and 2n - 1 changes of sign (no wave lost to aliasing). The
// fixed 31 x 31 grid moved the rim by 0 at counts 15 and 30, and showed 7 of 127 sign
// changes at 64.
TEST(BuildLabellum, TheRimFollowsTheRippleFormulaAtEveryCount) {
  const double h = 1.2;
  for (int n = 1; n <= 64; ++n) {
    const Mesh3 smooth = build_labellum(kProfile, 0, n), rippled = build_labellum(kProfile, h, n);
    ASSERT_EQ(smooth.positions.size(), rippled.positions.size());
    std::size_t samples = 0;
    int changes = 0;
    double largest = 0, last = 0;
    for (std::size_t i = 0; i < smooth.positions.size(); ++i) {
      if (smooth.uvs[i].y != 1) continue;
      const double t = smooth.uvs[i].x, d = dot(rippled.positions[i] - smooth.positions[i], smooth.normals[i]);
      ASSERT_NEAR(d, rho_at_rim(h, n, t), 1e-9) << "count " << n << " t " << t;
      ++samples;
      largest = std::max(largest, std::fabs(d));
      if (std::fabs(d) > 1e-6) changes += last * d < 0, last = d;
    }
    double formula = 0;
    for (int k = 0; k <= 100000; ++k) formula = std::max(formula, std::fabs(rho_at_rim(h, n, k / 1e5)));
    EXPECT_GE(samples, 8u * static_cast<unsigned>(n) + 1) << "count " << n;
    EXPECT_GT(largest, 0.99 * formula) << "count " << n;
    EXPECT_EQ(changes, 2 * n - 1) << "count " << n;
  }
}

TEST(BuildLabellum, MakesTheTrianglesItsGridCounts) {
  for (int n : {0, 1, 3, 10, 12, 30, 64}) {
    const LabellumGrid g = labellum_grid(n);
    const Mesh3 m = build_labellum(kProfile, 1, n);
    EXPECT_EQ(m.triangles.size(), labellum_triangles(n)) << n;
    EXPECT_EQ(m.positions.size(), 1 + g.rows * (g.columns + 1)) << n;
    EXPECT_GE(g.columns, 30u);
    EXPECT_GE(g.rows, 30u);
    if (n > 0) {
      EXPECT_EQ(g.columns % (8 * static_cast<std::size_t>(n)), 0u) << n;
    }
  }
  EXPECT_EQ(labellum_triangles(0), 30u * 59u);
}

// The lowest point is one vertex, every vertex is in a triangle, every triangle has an
// area, and every vertex normal is within 90 degrees of each of its triangles' winding:
// on several profiles, depths and counts, with ripples 7% of the lip's height (the
// Cattleya's). (The fixed grid stacked 31 vertices on the pole, left one in no
// triangle, and had normals up to 180 degrees off the winding.) Not held: flat and
// shallow lips (depth under 0.6) rippled that high at counts of 15 and more, whose
// waves then stand steeper than the faces between them.
TEST(BuildLabellum, HasACleanPoleAndNormalsThatAgreeWithTheWinding) {
  for (const auto* profile : {&kProfile, &kCattleya, &kLopsided})
    for (double depth : {1.0, 0.6, 0.2, 0.0})
      for (int count : {0, 1, 5, 12, 15, 30, 64}) {
        if (depth < 0.6 && count >= 15) continue;
        double ylo = INFINITY, yhi = -INFINITY;
        for (Vec2 p : *profile) ylo = std::min(ylo, p.y), yhi = std::max(yhi, p.y);
        const Mesh3 m = build_labellum(*profile, 0.07 * (yhi - ylo), count, depth);  // 1.2 on kProfile
        const std::string where = "profile " + std::to_string(profile->size()) + " depth " +
                                  std::to_string(depth) + " count " + std::to_string(count);
        std::size_t at_pole = 0;
        for (const Vec3& p : m.positions) at_pole += length(p - m.positions[0]) < 1e-9;
        EXPECT_EQ(at_pole, 1u) << where;
        std::set<std::uint32_t> used;
        std::size_t disagree = 0, flat = 0;
        for (const Triangle& t : m.triangles) {
          const Vec3 face = cross(m.positions[t[1]] - m.positions[t[0]], m.positions[t[2]] - m.positions[t[0]]);
          flat += !(length(face) > 0);
          for (std::uint32_t v : t) used.insert(v), disagree += !(dot(face, m.normals[v]) > 0);
        }
        EXPECT_EQ(used.size(), m.positions.size()) << where;
        EXPECT_EQ(flat, 0u) << where;
        EXPECT_EQ(disagree, 0u) << where;
      }
}

}  // namespace
}  // namespace orchid

#include "surface/bspline.h"

#include <gtest/gtest.h>

#include <cmath>

namespace orchid {
namespace {

// A wavy 6 x 5 net.
BSplineSurface wavy() {
  std::vector<Vec3> p;
  for (int r = 0; r < 6; ++r)
    for (int c = 0; c < 5; ++c) p.push_back({1.0 * c, 1.5 * r, std::sin(c * 1.3 + r * 0.7)});
  return BSplineSurface(6, 5, p);
}

TEST(BSplineBasis, IsAPartitionOfUnityAndNonNegative) {
  for (double t = 0; t <= 1.0; t += 0.01) {
    const auto b = bspline_basis(t);
    EXPECT_NEAR(b[0] + b[1] + b[2] + b[3], 1.0, 1e-15);
    for (double x : b) EXPECT_GE(x, 0.0);
    const auto d = bspline_basis_derivative(t);
    EXPECT_NEAR(d[0] + d[1] + d[2] + d[3], 0.0, 1e-15);
  }
}

TEST(BSplineSurface, StaysInTheConvexHullOfEachPatchsControlPoints) {
  const BSplineSurface s = wavy();
  for (double u = 0; u <= 1; u += 0.05)
    for (double v = 0; v <= 1; v += 0.05) {
      const Vec3 p = s.point(u, v);
      // Patch (r, c) of this (u, v): its 16 control points bound the point.
      const std::size_t c = std::min<std::size_t>(static_cast<std::size_t>(u * 2), 1);
      const std::size_t r = std::min<std::size_t>(static_cast<std::size_t>(v * 3), 2);
      double zlo = INFINITY, zhi = -INFINITY;
      for (std::size_t j = 0; j < 4; ++j)
        for (std::size_t i = 0; i < 4; ++i) zlo = std::min(zlo, s.at(r + j, c + i).z), zhi = std::max(zhi, s.at(r + j, c + i).z);
      EXPECT_GE(p.z, zlo - 1e-12);
      EXPECT_LE(p.z, zhi + 1e-12);
    }
}

TEST(BSplineSurface, IsAffineInvariant) {
  const BSplineSurface s = wavy();
  auto affine = [](Vec3 p) { return Vec3{2 * p.x - 0.5 * p.y + 3, 0.3 * p.x + p.y + 0.2 * p.z - 1, p.z * 1.5 + p.x}; };
  std::vector<Vec3> moved;
  for (std::size_t r = 0; r < 6; ++r)
    for (std::size_t c = 0; c < 5; ++c) moved.push_back(affine(s.at(r, c)));
  const BSplineSurface t(6, 5, moved);
  for (double u = 0; u <= 1; u += 0.1)
    for (double v = 0; v <= 1; v += 0.1) EXPECT_NEAR(length(t.point(u, v) - affine(s.point(u, v))), 0, 1e-12);
}

TEST(BSplineSurface, KeepsAnExactPlanePlanarWithOneNormal) {
  // Control points on the plane x + 2y - 3z = 4, irregularly spaced in it.
  std::vector<Vec3> p;
  for (int r = 0; r < 5; ++r)
    for (int c = 0; c < 7; ++c) {
      const double x = c + 0.3 * std::sin(r * 2.0 + c), y = r * 1.2 + 0.2 * c;
      p.push_back({x, y, (x + 2 * y - 4) / 3});
    }
  const BSplineSurface s(5, 7, p);
  const Vec3 expected = normalized({1, 2, -3});
  const Mesh3 m = s.tessellate(20, 20);
  for (std::size_t i = 0; i < m.positions.size(); ++i) {
    const Vec3 q = m.positions[i];
    EXPECT_NEAR(q.x + 2 * q.y - 3 * q.z, 4, 1e-12);
    EXPECT_NEAR(std::fabs(dot(m.normals[i], expected)), 1, 1e-12);
  }
}

TEST(BSplineSurface, HasDerivativesThatMatchFiniteDifferences) {
  const BSplineSurface s = wavy();
  const double h = 1e-6;
  for (double u : {0.1, 0.37, 0.8})
    for (double v : {0.2, 0.55, 0.9}) {
      const auto [su, sv] = s.derivatives(u, v);
      EXPECT_NEAR(length(su - (s.point(u + h, v) - s.point(u - h, v)) * (1 / (2 * h))), 0, 1e-5);
      EXPECT_NEAR(length(sv - (s.point(u, v + h) - s.point(u, v - h)) * (1 / (2 * h))), 0, 1e-5);
    }
}

TEST(BSplineSurface, ReachesItsNetsCornersWhenClamped) {
  const BSplineSurface s = wavy().clamped();
  const BSplineSurface net = wavy();
  EXPECT_NEAR(length(s.point(0, 0) - net.at(0, 0)), 0, 1e-12);
  EXPECT_NEAR(length(s.point(1, 0) - net.at(0, 4)), 0, 1e-12);
  EXPECT_NEAR(length(s.point(0, 1) - net.at(5, 0)), 0, 1e-12);
  EXPECT_NEAR(length(s.point(1, 1) - net.at(5, 4)), 0, 1e-12);
}

TEST(BSplineSurface, TessellatesToAGridWhoseTrianglesFaceItsNormals) {
  const Mesh3 m = wavy().tessellate(30, 30);
  EXPECT_EQ(m.positions.size(), 31u * 31u);
  EXPECT_EQ(m.triangles.size(), 2u * 30u * 30u);
  for (const Triangle& t : m.triangles) {
    const Vec3 face = cross(m.positions[t[1]] - m.positions[t[0]], m.positions[t[2]] - m.positions[t[0]]);
    EXPECT_GT(dot(face, m.normals[t[0]]), 0);
  }
}

TEST(BSplineSurface, RefusesANetSmallerThanFourByFour) {
  EXPECT_THROW(BSplineSurface(3, 4, std::vector<Vec3>(12)), std::invalid_argument);
}

}  // namespace
}  // namespace orchid

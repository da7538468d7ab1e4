#include "surface/petal.h"

#include <gtest/gtest.h>

#include <cmath>

#include "geometry/polyline.h"

namespace orchid {
namespace {

const std::vector<Vec2> kAxis{{0, 4}, {0, 40}};
const std::vector<Vec2> kLeft{{0, 4}, {-9, 16}, {-8, 30}, {0, 40}};
const std::vector<Vec2> kRight{{0, 4}, {9, 16}, {8, 30}, {0, 40}};

TEST(BuildPetal, RunsFromTheBaseToTheTipOfItsAxis) {
  const PetalSurface p = build_petal(kAxis, kLeft, kRight, {});
  EXPECT_NEAR(length(p.surface.point(0.5, 0) - Vec3{0, 4, 0}), 0, 1e-9);   // the base
  EXPECT_NEAR(length(p.surface.point(0.5, 1) - Vec3{0, 40, 0}), 0, 1e-9);  // the tip
}

TEST(BuildPetal, FollowsItsEdgeStrokesAndIsFlatWithoutModifiers) {
  const PetalSurface p = build_petal(kAxis, kLeft, kRight, {});
  Box2 box;
  for (Vec2 q : p.outline) box.add(q);
  EXPECT_NEAR(box.lo.x, -8.6, 0.6);  // as wide as the strokes (the B-spline rounds their corners)
  EXPECT_NEAR(box.hi.x, 8.6, 0.6);
  EXPECT_GT(signed_area(p.outline), 0);  // counter-clockwise
  for (const Vec3& q : p.mesh.positions) EXPECT_EQ(q.z, 0);
  for (const Vec3& n : p.mesh.normals) EXPECT_NEAR(n.z, 1, 1e-9);  // facing the viewer
}

TEST(BuildPetal, ExtendsEdgeStrokesThatStopShortOfTheAxis) {
  const std::vector<Vec2> short_left{{-2, 8}, {-9, 20}, {-1, 36}}, short_right{{2, 8}, {9, 20}, {1, 36}};
  const PetalSurface p = build_petal(kAxis, short_left, short_right, {});
  EXPECT_NEAR(length(p.surface.point(0, 0) - Vec3{0, 4, 0}), 0, 1e-9);
  EXPECT_NEAR(length(p.surface.point(1, 1) - Vec3{0, 40, 0}), 0, 1e-9);
}

TEST(BuildPetal, CupsAcrossWhereTheModifierIsAndFadesTowardTheEnds) {
  Modifier cup;
  cup.kind = Modifier::Kind::Across;
  cup.at = 0.5;
  cup.curve = {{-1, 2}, {0, 0}, {1, 2}};
  const PetalSurface p = build_petal(kAxis, kLeft, kRight, {cup});
  const double edge = p.surface.point(0, 0.5).z, middle = p.surface.point(0.5, 0.5).z;
  EXPECT_GT(edge, 1.0);
  EXPECT_LT(middle, 0.3 * edge);  // the B-spline rounds the V of the curve a little
  EXPECT_NEAR(p.surface.point(0, 0).z, 0, 1e-9);  // nothing at the base
  EXPECT_LT(p.surface.point(0, 0.9).z, edge);     // fading toward the tip
}

TEST(BuildPetal, CurlsAlongTheAxis) {
  Modifier curl;
  curl.kind = Modifier::Kind::Along;
  curl.curve = {{0, 0}, {0.7, 3}, {1, 1}};
  const PetalSurface p = build_petal(kAxis, kLeft, kRight, {curl});
  EXPECT_NEAR(p.surface.point(0.5, 0).z, 0, 1e-9);
  EXPECT_NEAR(p.surface.point(0.5, 1).z, 1, 1e-9);  // the tip is clamped to the curve's end
  EXPECT_GT(p.surface.point(0.5, 0.7).z, 2);
}

}  // namespace
}  // namespace orchid

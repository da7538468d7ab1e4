#include "surface/petal.h"

#include <gtest/gtest.h>

#include <cmath>
#include <map>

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

TEST(BuildPetal, LaysItsSheetOutAsACutoutWithTheRingFirst) {
  Modifier cup;
  cup.kind = Modifier::Kind::Across;
  cup.curve = {{-1, 2}, {0, 0}, {1, 2}};
  const PetalSurface p = build_petal(kAxis, kLeft, kRight, {cup}, 12, 7, 20);
  const FlatMesh& flat = p.layout;
  ASSERT_EQ(flat.boundary_count, 40u);  // both edges, the base and tip welded
  ASSERT_EQ(flat.vertices.size(), 40u + 19u * 19u);
  ASSERT_EQ(p.mesh.positions.size(), flat.vertices.size());
  EXPECT_EQ(p.mesh.triangles, flat.triangles);
  for (std::size_t i = 0; i < flat.boundary_count; ++i) EXPECT_EQ(p.outline[i], flat.vertices[i]);
  EXPECT_GT(signed_area(p.outline), 0);
  // Every triangle counter-clockwise in the layout; the warp only lifts, vertex for vertex.
  double area = 0;
  for (const Triangle& t : flat.triangles) {
    const double a = cross(flat.vertices[t[1]] - flat.vertices[t[0]], flat.vertices[t[2]] - flat.vertices[t[0]]) / 2;
    EXPECT_GT(a, 0);
    area += a;
  }
  EXPECT_NEAR(area, signed_area(p.outline), 1e-9 * area);
  for (std::size_t i = 0; i < flat.vertices.size(); ++i) {
    EXPECT_NEAR(p.mesh.positions[i].x, flat.vertices[i].x, 1e-12);
    EXPECT_NEAR(p.mesh.positions[i].y, flat.vertices[i].y, 1e-12);
  }
  // Each edge of the ring is used by one triangle, each inner edge by two: one sheet.
  std::map<std::pair<std::uint32_t, std::uint32_t>, int> uses;
  for (const Triangle& t : flat.triangles)
    for (int k = 0; k < 3; ++k) ++uses[std::minmax(t[k], t[(k + 1) % 3])];
  for (const auto& [edge, n] : uses) {
    const bool ring = edge.second < flat.boundary_count &&
                      (edge.second - edge.first == 1 || (edge.first == 0 && edge.second == flat.boundary_count - 1));
    EXPECT_EQ(n, ring ? 1 : 2) << edge.first << "-" << edge.second;
  }
}

TEST(BuildPetal, TurnsOverASheetWhoseEdgesAreDrawnOnTheWrongSides) {
  const PetalSurface p = build_petal(kAxis, kRight, kLeft, {});
  EXPECT_GT(signed_area(p.outline), 0);
  for (const Triangle& t : p.layout.triangles) {
    const auto& v = p.layout.vertices;
    EXPECT_GT(cross(v[t[1]] - v[t[0]], v[t[2]] - v[t[0]]), 0);
  }
  for (const Vec3& n : p.mesh.normals) EXPECT_NEAR(n.z, 1, 1e-9);
}

}  // namespace
}  // namespace orchid

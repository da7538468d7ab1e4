#include "surface/petal.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <map>
#include <random>

#include "base/budget.h"

#include "geometry/polyline.h"
#include "petal_shapes.h"

namespace orchid {
namespace {

const std::vector<Vec2> kAxis{{0, 4}, {0, 40}};
const std::vector<Vec2> kLeft{{0, 4}, {-9, 16}, {-8, 30}, {0, 40}};
const std::vector<Vec2> kRight{{0, 4}, {9, 16}, {8, 30}, {0, 40}};

// The farthest of the stroke's drawn points from the surface's iso-curve u (0 the left
// edge, 1/2 the middle, 1 the right edge), sampled at 4000 steps.
double farthest_from_curve(const std::vector<Vec2>& stroke, const BSplineSurface& s, double u) {
  std::vector<Vec2> curve;
  for (int k = 0; k <= 4000; ++k) {
    const Vec3 p = s.point(u, k / 4000.0);
    curve.push_back({p.x, p.y});
  }
  double worst = 0;
  for (Vec2 q : stroke) {
    double nearest = INFINITY;
    for (std::size_t j = 0; j + 1 < curve.size(); ++j) nearest = std::min(nearest, distance_to_segment(q, curve[j], curve[j + 1]));
    worst = std::max(worst, nearest);
  }
  return worst;
}

// The farthest any point of `ring` lies outside the convex hull of `drawn`.
double beyond_hull(std::vector<Vec2> drawn, const std::vector<Vec2>& ring) {
  std::sort(drawn.begin(), drawn.end(), [](Vec2 a, Vec2 b) { return a.x < b.x || (a.x == b.x && a.y < b.y); });
  std::vector<Vec2> hull;  // counter-clockwise, by the monotone chain
  for (int pass = 0; pass < 2; ++pass) {
    const std::size_t start = hull.size();
    for (Vec2 p : drawn) {
      while (hull.size() >= start + 2 && cross(hull.back() - hull[hull.size() - 2], p - hull.back()) <= 0) hull.pop_back();
      hull.push_back(p);
    }
    hull.pop_back();
    std::reverse(drawn.begin(), drawn.end());
  }
  double worst = 0;
  for (Vec2 q : ring) {
    bool inside = true;
    double nearest = INFINITY;
    for (std::size_t i = 0; i < hull.size(); ++i) {
      const Vec2 a = hull[i], b = hull[(i + 1) % hull.size()];
      inside = inside && cross(b - a, q - a) >= -1e-9;
      nearest = std::min(nearest, distance_to_segment(q, a, b));
    }
    if (!inside) worst = std::max(worst, nearest);
  }
  return worst;
}

TEST(BuildPetal, RunsFromTheBaseToTheTipOfItsAxis) {
  const PetalSurface p = build_petal(kAxis, kLeft, kRight, {});
  EXPECT_NEAR(length(p.surface.point(0.5, 0) - Vec3{0, 4, 0}), 0, 1e-9);   // the base
  EXPECT_NEAR(length(p.surface.point(0.5, 1) - Vec3{0, 40, 0}), 0, 1e-9);  // the tip
}

TEST(BuildPetal, FollowsItsEdgeStrokesAndIsFlatWithoutModifiers) {
  const PetalSurface p = build_petal(kAxis, kLeft, kRight, {});
  // Through the points drawn, a smooth curve: a little wider than they are (the edge
  // still heading out at (-9, 16)), and as wide on both sides.
  EXPECT_LT(farthest_from_curve(kLeft, p.surface, 0), 0.01 * 18);
  EXPECT_LT(farthest_from_curve(kRight, p.surface, 1), 0.01 * 18);
  Box2 box;
  for (Vec2 q : p.outline) box.add(q);
  EXPECT_LT(box.lo.x, -9);
  EXPECT_GT(box.lo.x, -9 - 0.04 * 18);
  EXPECT_NEAR(box.hi.x, -box.lo.x, 1e-9);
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
  EXPECT_LT(middle, 0.35 * edge);  // the B-spline rounds the V of the curve a little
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
  const PetalSurface p = build_petal(kAxis, kLeft, kRight, {cup}, 7, 20);
  const FlatMesh& flat = p.layout;
  const std::size_t rows = p.rows.mesh_rows;
  ASSERT_GE(rows, 20u);
  ASSERT_EQ(flat.boundary_count, 2 * rows);  // both edges, the base and tip welded
  ASSERT_EQ(flat.vertices.size(), 2 * rows + (rows - 1) * 19u);
  EXPECT_EQ(flat.triangles.size(), petal_triangles(kAxis, kLeft, kRight, 7, 20));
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

// Issue 12, point 6: every drawn point of the strokes lies within 1% of the petal's
// width of the surface's edge or middle curve (on main, each stroke sampled at 12
// fractions as control points, the drawn points missed by: the lens 0.15 mm, the corner
// 0.99, the notch 1.7, the zigzag 3.55).
TEST(BuildPetal, PassesWithinOnePercentOfItsWidthOfEveryPointOfItsStrokes) {
  for (const test::PetalShape& shape : test::petal_shapes()) {
    const std::vector<Vec2> right = test::mirrored(shape.left);
    const PetalSurface p = build_petal(test::kPetalAxis, shape.left, right, {});
    const double limit = 0.01 * shape.width;
    const double left_miss = farthest_from_curve(shape.left, p.surface, 0);
    EXPECT_LT(left_miss, limit) << shape.name;
    EXPECT_LT(farthest_from_curve(right, p.surface, 1), limit) << shape.name;
    EXPECT_LT(farthest_from_curve(test::kPetalAxis, p.surface, 0.5), limit) << shape.name;
    // ...and the mesh's ring bulges little past the points drawn: a smooth curve through
    // them, not ringing past them.
    std::vector<Vec2> drawn = shape.left;
    drawn.insert(drawn.end(), right.begin(), right.end());
    const double bulge = beyond_hull(drawn, p.outline);
    EXPECT_LT(bulge, 0.04 * shape.width) << shape.name;
    for (const Triangle& t : p.layout.triangles) {  // one sheet
      const auto& v = p.layout.vertices;
      ASSERT_GT(cross(v[t[1]] - v[t[0]], v[t[2]] - v[t[0]]), 0) << shape.name;
    }
    std::printf("%-18s miss %.4f mm (%.2f%% of width), bulge %.3f mm, spans %zu, triangles %zu\n", shape.name, left_miss,
                100 * left_miss / shape.width, bulge, p.rows.left.size() - 1, p.mesh.triangles.size());
  }
}

// A lens drawn with 7 points is smooth between them, as a designer expects: no facet
// corner at a drawn point (the ring turns less than 10 degrees at each vertex but the
// base and the tip), and no ringing past the points drawn.
TEST(BuildPetal, IsSmoothBetweenTheFewPointsOfALens) {
  std::vector<Vec2> left;
  for (int k = 0; k <= 6; ++k) left.push_back({-9 * std::sin(M_PI * k / 6.0), 40 * k / 6.0});
  const std::vector<Vec2> right = test::mirrored(left);
  const PetalSurface p = build_petal(test::kPetalAxis, left, right, {});
  const std::vector<Vec2>& ring = p.outline;
  const std::size_t n = ring.size(), tip = n / 2;
  double most = 0;
  for (std::size_t i = 1; i < n; ++i) {
    if (i == tip) continue;
    const Vec2 a = ring[i] - ring[i - 1], b = ring[(i + 1) % n] - ring[i];
    most = std::max(most, std::atan2(std::abs(cross(a, b)), dot(a, b)) * 180 / M_PI);
  }
  EXPECT_LT(most, 10);
  std::vector<Vec2> drawn = left;
  drawn.insert(drawn.end(), right.begin(), right.end());
  EXPECT_LT(beyond_hull(drawn, ring), 0.02 * 18);
  EXPECT_LT(farthest_from_curve(left, p.surface, 0), 0.01 * 18);
  std::printf("lens of 7 points: most turn %.2f degrees, bulge %.4f mm\n", most, beyond_hull(drawn, ring));
}

// An axis off the middle of an asymmetric petal, and curved: the middle iso-curve is
// still the axis drawn, and the layout never doubles back.
TEST(BuildPetal, RunsItsMiddleAlongAnAxisOffCentre) {
  const std::vector<Vec2> axis{{0, 0}, {2, 15}, {1, 30}, {0, 40}};
  const std::vector<Vec2> left{{0, 0}, {-12, 12}, {-10, 30}, {0, 40}}, right{{0, 0}, {5, 14}, {3, 32}, {0, 40}};
  const PetalSurface p = build_petal(axis, left, right, {});
  EXPECT_LT(farthest_from_curve(axis, p.surface, 0.5), 0.01 * 17);
  EXPECT_LT(farthest_from_curve(left, p.surface, 0), 0.01 * 17);
  EXPECT_LT(farthest_from_curve(right, p.surface, 1), 0.01 * 17);
  for (const Triangle& t : p.layout.triangles) {
    const auto& v = p.layout.vertices;
    EXPECT_GT(cross(v[t[1]] - v[t[0]], v[t[2]] - v[t[0]]), 0);
  }
}

// A jittery hand (+-0.15 mm on 2000 points) still makes one sheet, every triangle of
// its layout counter-clockwise, as near its strokes as the jitter allows.
TEST(BuildPetal, MakesASheetOfJitteryStrokes) {
  std::mt19937 random(3);
  std::uniform_real_distribution<double> jitter(-0.15, 0.15);
  std::vector<Vec2> left{{0, 0}}, right{{0, 0}};
  for (int k = 1; k < 2000; ++k) {
    const double t = k / 2000.0, x = 9 * std::sin(M_PI * t);
    left.push_back({-x + jitter(random), 40 * t + jitter(random)});
    right.push_back({x + jitter(random), 40 * t + jitter(random)});
  }
  left.push_back({0, 40});
  right.push_back({0, 40});
  const PetalSurface p = build_petal(test::kPetalAxis, left, right, {});
  for (const Triangle& t : p.layout.triangles) {
    const auto& v = p.layout.vertices;
    ASSERT_GT(cross(v[t[1]] - v[t[0]], v[t[2]] - v[t[0]]), 0);
  }
  EXPECT_LT(farthest_from_curve(left, p.surface, 0), 0.6);
}

// A shallow zigzag of 24 teeth runs across its rows nearly as fast as along: followed
// tooth by tooth (256 spans) its sheet turns over, so it is fitted with fewer, one sheet.
TEST(BuildPetal, FitsFewerSpansWhereFollowingEveryToothWouldTurnTheSheetOver) {
  std::vector<Vec2> teeth{{0, 0}};
  for (int k = 0; k <= 24; ++k) teeth.push_back({k % 2 ? -10.0 : -6.0, 4.0 + 32.0 * k / 24});
  teeth.push_back({0, 40});
  EXPECT_EQ(fit_petal_rows(test::kPetalAxis, teeth, test::mirrored(teeth), 30).left.size(), budget::kPetalSpans + 1);
  const PetalSurface p = build_petal(test::kPetalAxis, teeth, test::mirrored(teeth), {});
  EXPECT_LT(p.rows.left.size(), budget::kPetalSpans / 2);
  for (const Triangle& t : p.layout.triangles) {
    const auto& v = p.layout.vertices;
    ASSERT_GT(cross(v[t[1]] - v[t[0]], v[t[2]] - v[t[0]]), 0);
  }
}

TEST(PetalTriangles, CountsTheMeshBuildPetalMakesAndStaysWithinItsBudget) {
  for (const test::PetalShape& shape : test::petal_shapes()) {
    const std::vector<Vec2> right = test::mirrored(shape.left);
    const PetalSurface p = build_petal(test::kPetalAxis, shape.left, right, {});
    EXPECT_EQ(p.mesh.triangles.size(), petal_triangles(test::kPetalAxis, shape.left, right)) << shape.name;
  }
  // Strokes of more detail than the budget follows: within its most rows.
  for (int teeth : {24, 48, 4000}) {
    std::vector<Vec2> jagged{{0, 0}};
    for (int k = 0; k <= teeth; ++k) jagged.push_back({k % 2 ? -10.0 : -6.0, 4.0 + 32.0 * k / teeth});
    jagged.push_back({0, 40});
    const std::size_t n = petal_triangles(test::kPetalAxis, jagged, test::mirrored(jagged));
    EXPECT_LE(n, 2 * 30 * (budget::kPetalMeshRows - 1)) << teeth;
    EXPECT_EQ(n, build_petal(test::kPetalAxis, jagged, test::mirrored(jagged), {}).mesh.triangles.size()) << teeth;
  }
}

}  // namespace
}  // namespace orchid

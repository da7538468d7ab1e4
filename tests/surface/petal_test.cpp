#include "surface/petal.h"

#include <gtest/gtest.h>

#include <cmath>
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

TEST(BuildPetal, RunsFromTheBaseToTheTipOfItsAxis) {
  const PetalSurface p = build_petal(kAxis, kLeft, kRight, {});
  EXPECT_NEAR(length(p.surface.point(0.5, 0) - Vec3{0, 4, 0}), 0, 1e-9);   // the base
  EXPECT_NEAR(length(p.surface.point(0.5, 1) - Vec3{0, 40, 0}), 0, 1e-9);  // the tip
}

TEST(BuildPetal, FollowsItsEdgeStrokesAndIsFlatWithoutModifiers) {
  const PetalSurface p = build_petal(kAxis, kLeft, kRight, {});
  Box2 box;
  for (Vec2 q : p.outline) box.add(q);
  EXPECT_NEAR(box.lo.x, -9, 0.05);  // as wide as the strokes: the mesh reaches their corners
  EXPECT_NEAR(box.hi.x, 9, 0.05);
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

// The farthest of the stroke's points, every 0.05 mm along it, from the surface's
// iso-curve u (0 the left edge, 1/2 the middle, 1 the right edge), sampled at 4000 steps.
double farthest_from_curve(const std::vector<Vec2>& stroke, const BSplineSurface& s, double u) {
  std::vector<Vec2> curve;
  for (int k = 0; k <= 4000; ++k) {
    const Vec3 p = s.point(u, k / 4000.0);
    curve.push_back({p.x, p.y});
  }
  double worst = 0;
  for (std::size_t i = 0; i + 1 < stroke.size(); ++i) {
    const int steps = std::max(1, static_cast<int>(std::ceil(distance(stroke[i], stroke[i + 1]) / 0.05)));
    for (int k = 0; k <= steps; ++k) {
      const Vec2 q = lerp(stroke[i], stroke[i + 1], static_cast<double>(k) / steps);
      double nearest = INFINITY;
      for (std::size_t j = 0; j + 1 < curve.size(); ++j) nearest = std::min(nearest, distance_to_segment(q, curve[j], curve[j + 1]));
      worst = std::max(worst, nearest);
    }
  }
  return worst;
}

// Issue 12, point 6: every point of the strokes lies within 1% of the petal's width of
// the surface's edge or middle curve (before the strokes were fitted, the lens's edges
// missed by 0.15 mm, the corner's by 0.99, the notch's by 2.21 and the zigzag's by 3.55).
TEST(BuildPetal, PassesWithinOnePercentOfItsWidthOfEveryPointOfItsStrokes) {
  for (const test::PetalShape& shape : test::petal_shapes()) {
    const std::vector<Vec2> right = test::mirrored(shape.left);
    const PetalSurface p = build_petal(test::kPetalAxis, shape.left, right, {});
    const double limit = 0.01 * shape.width;
    EXPECT_LT(farthest_from_curve(shape.left, p.surface, 0), limit) << shape.name;
    EXPECT_LT(farthest_from_curve(right, p.surface, 1), limit) << shape.name;
    EXPECT_LT(farthest_from_curve(test::kPetalAxis, p.surface, 0.5), limit) << shape.name;
    // ...and the surface goes no farther out than the strokes do (no ringing past them).
    for (int k = 0; k <= 400; ++k) EXPECT_GT(p.surface.point(0, k / 400.0).x, -shape.width / 2 - limit) << shape.name;
    for (const Triangle& t : p.layout.triangles) {  // one sheet
      const auto& v = p.layout.vertices;
      ASSERT_GT(cross(v[t[1]] - v[t[0]], v[t[2]] - v[t[0]]), 0) << shape.name;
    }
    // The mesh's ring reaches the strokes' farthest points too.
    Box2 box;
    for (Vec2 q : p.outline) box.add(q);
    EXPECT_NEAR(box.size().x, shape.width, 2 * limit) << shape.name;
  }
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

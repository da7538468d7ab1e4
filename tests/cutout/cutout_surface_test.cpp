#include "cutout/cutout_surface.h"

#include <gtest/gtest.h>

#include <algorithm>

#include "geometry/polyline.h"
#include "mesh_checks.h"
#include "preprocess/outline.h"
#include "shapes.h"

namespace orchid {
namespace {

std::vector<Vec2> prepared(const std::vector<Vec2>& input, double spacing) {
  return std::get<PreparedOutline>(prepare_outline(input, spacing)).ring;
}

struct Case {
  const char* name;
  std::vector<Vec2> outline;
  double spacing;
};

class CutoutSurface : public ::testing::TestWithParam<Case> {};

TEST_P(CutoutSurface, IsAManifoldDiskOfThePolygonsAreaWithWellShapedTriangles) {
  const auto ring = prepared(GetParam().outline, GetParam().spacing);
  const FlatMesh mesh = build_cutout_surface(ring, GetParam().spacing);
  EXPECT_TRUE(test::is_manifold_disk(mesh));
  EXPECT_NEAR(test::total_area(mesh), signed_area(ring), 1e-9 * signed_area(ring));
  EXPECT_GT(mesh.vertices.size(), mesh.boundary_count);  // it has an interior
  EXPECT_GT(test::min_angle_degrees(mesh), 20.0);        // no slivers
}

INSTANTIATE_TEST_SUITE_P(Shapes, CutoutSurface,
                         ::testing::Values(Case{"circle", test::circle(200, 15), 1.0},
                                           Case{"rectangle", test::rectangle(30, 8), 0.8},
                                           Case{"long_thin", test::rectangle(60, 2.5), 0.5},
                                           Case{"wavy", test::wavy(1000, 20, 0.3, 5), 1.2},
                                           Case{"dumbbell", test::dumbbell(0.2), 0.6}),
                         [](const auto& test_info) { return std::string(test_info.param.name); });

TEST(CutoutSurfaceBoundary, KeepsTheRingAsTheFirstVertices) {
  const auto ring = prepared(test::circle(100, 10), 1.0);
  const FlatMesh mesh = build_cutout_surface(ring, 1.0);
  ASSERT_EQ(mesh.boundary_count, ring.size());
  for (std::size_t i = 0; i < ring.size(); ++i) EXPECT_EQ(mesh.vertices[i], ring[i]);
}

}  // namespace
}  // namespace orchid

namespace orchid {
namespace {

bool has_edge(const FlatMesh& mesh, std::uint32_t u, std::uint32_t v) {
  for (const Triangle& t : mesh.triangles)
    for (int k = 0; k < 3; ++k)
      if ((t[k] == u && t[(k + 1) % 3] == v) || (t[k] == v && t[(k + 1) % 3] == u)) return true;
  return false;
}

TEST(CutoutSurfaceHinges, WithNoHingesIsTheMeshWithout) {
  const auto ring = prepared(test::dumbbell(0.2), 0.6);
  const FlatMesh a = build_cutout_surface(ring, 0.6), b = build_cutout_surface(ring, 0.6, {});
  EXPECT_EQ(a.vertices, b.vertices);
  EXPECT_EQ(a.triangles, b.triangles);
}

TEST(CutoutSurfaceHinges, MakesAChordBetweenRingVerticesARowOfEdgesWithTheLatticeClear) {
  const auto ring = prepared(test::circle(200, 15), 1.0);
  const std::uint32_t i0 = 5, i1 = static_cast<std::uint32_t>(ring.size() / 2 + 5);
  const Vec2 from = ring[i0], to = ring[i1];
  const FlatMesh mesh = build_cutout_surface(ring, 1.0, {{from, to}});
  EXPECT_TRUE(test::is_manifold_disk(mesh));
  EXPECT_NEAR(test::total_area(mesh), signed_area(ring), 1e-9 * signed_area(ring));
  EXPECT_EQ(mesh.boundary_count, ring.size());
  // The vertices on the chord, in order along it, joined by edges.
  std::vector<std::pair<double, std::uint32_t>> on;
  const Vec2 d = to - from;
  for (std::uint32_t i = 0; i < mesh.vertices.size(); ++i) {
    const double off = distance_to_segment(mesh.vertices[i], from, to);
    if (off < 1e-9) {
      on.push_back({dot(mesh.vertices[i] - from, d), i});
    } else if (i >= mesh.boundary_count) {
      EXPECT_GT(off, 0.4) << "a lattice point next to the hinge";
    }
  }
  std::sort(on.begin(), on.end());
  ASSERT_GT(on.size(), 20u);
  EXPECT_EQ(on.front().second, i0);
  EXPECT_EQ(on.back().second, i1);
  for (std::size_t k = 0; k + 1 < on.size(); ++k) EXPECT_TRUE(has_edge(mesh, on[k].second, on[k + 1].second));
}

TEST(CutoutSurfaceHinges, SplitsRingEdgesWhereACreaseMeetsThemAndKeepsTheRingNumbered) {
  const auto ring = prepared(test::rectangle(20, 10), 0.5);
  const FlatMesh mesh = build_cutout_surface(ring, 0.5, {{{11, -2}, {14, 12}}});
  EXPECT_NEAR(test::total_area(mesh), 200, 1e-9);
  ASSERT_EQ(mesh.boundary_count, ring.size());
  for (std::size_t i = 0; i < ring.size(); ++i) EXPECT_EQ(mesh.vertices[i], ring[i]);
  for (const Triangle& t : mesh.triangles) {
    const Vec2 a = mesh.vertices[t[0]], b = mesh.vertices[t[1]], c = mesh.vertices[t[2]];
    EXPECT_GT(cross(b - a, c - a), 0);
    // No triangle straddles the crease: its corners are all on one side or on it.
    const auto side = [](Vec2 p) { return cross(Vec2{3, 14}, p - Vec2{11, -2}); };
    const double lo = std::min({side(a), side(b), side(c)}), hi = std::max({side(a), side(b), side(c)});
    EXPECT_FALSE(lo < -1e-9 && hi > 1e-9);
  }
}

}  // namespace
}  // namespace orchid

#include "cutout/cutout_surface.h"

#include <gtest/gtest.h>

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

// A three-stroke part: its B-spline sheet, refused when the strokes enclose none, and
// folded by its flat layout with its warp carried along.
#include "flower/three_stroke_part.h"

#include <gtest/gtest.h>

#include "documents.h"
#include "flower/layers.h"

namespace orchid {
namespace {

using test::build;

// A sepal from three strokes, cupped by a modifier, with and without a crease across it.
std::string three_stroke_sepal(const std::string& operations) {
  return R"({"format": "orchid/1", "head": [0, 0], "components": [
    {"id": "s", "kind": "sepal", "snap": false, "axis": [[0, 4], [0, 40]],
     "left": [[0, 4], [-9, 16], [-8, 30], [0, 40]], "right": [[0, 4], [9, 16], [8, 30], [0, 40]],
     "modifiers": [{"across": 0.5, "curve": [[-1, 2], [0, 0], [1, 2]]}]}],
    "operations": [)" + operations + "]}";
}

TEST(ThreeStrokePart, RefusesAThreeStrokePartWithBothEdgesOnOneSide) {
  EXPECT_NE(test::only(R"({"format": "orchid/1", "components": [{"id": "p", "kind": "petal",
    "axis": [[0, 0], [20, 0]], "left": [[0, 0], [10, 5], [20, 0]], "right": [[0, 0], [10, 3], [20, 0]]}]})")
                .message.find("do not enclose a sheet"),
            std::string::npos);
}

TEST(ThreeStrokePart, FoldsByItsFlatLayoutAndCarriesItsWarp) {
  Problems problems;
  auto plain = build(three_stroke_sepal(""), problems);
  auto creased = build(three_stroke_sepal(
      R"({"crease": {"component": "s", "line": [[-20, 25], [20, 25]], "side": [0, 35], "angle": 90}})"), problems);
  ASSERT_TRUE(plain && creased) << format_problem(problems.list().at(0));
  const Part &before = plain->parts[0], &after = creased->parts[0];
  ASSERT_EQ(before.mesh.positions.size(), after.mesh.positions.size());
  ASSERT_EQ(after.folds.size(), 1u);
  const double plane = kLayerGapMetres / 0.001 * default_layer(ComponentKind::Sepal);
  double tip_z = 0;
  for (std::size_t i = 0; i < after.flat.vertices.size(); ++i) {
    const Vec2 p = after.flat.vertices[i];
    if (p.y < 24.9) {
      EXPECT_EQ(after.mesh.positions[i], before.mesh.positions[i]);  // below the crease, untouched
    }
    if (p.y > 25.1) {
      // A hinge at 90 degrees: the flat distance past the crease becomes height, and the
      // cup's lift (toward +z before) now points back down the axis, toward -y.
      const Vec3 q = after.mesh.positions[i], lifted = before.mesh.positions[i];
      EXPECT_NEAR(q.z - plane, p.y - 25, 1e-9);
      EXPECT_NEAR(q.y, 25 - (lifted.z - plane), 1e-9);
      EXPECT_NEAR(q.x, lifted.x, 1e-9);
    }
    tip_z = std::max(tip_z, after.mesh.positions[i].z - plane);
  }
  EXPECT_NEAR(tip_z, 15, 1e-6);  // the tip, 15 past the crease, stands straight up
  for (const Vec3& n : after.mesh.normals) EXPECT_NEAR(length(n), 1, 1e-9);
}

TEST(ThreeStrokePart, KeepsItsOwnNormalsWhenNothingFoldsIt) {
  Problems problems;
  auto doc = test::read(three_stroke_sepal(""), problems);
  ASSERT_TRUE(doc);
  auto at_zero = build_three_stroke_part(*doc, doc->components[0], {}, 0, true, problems);
  auto raised = build_three_stroke_part(*doc, doc->components[0], {}, 3, true, problems);
  ASSERT_TRUE(at_zero && raised);
  ASSERT_EQ(at_zero->mesh.positions.size(), raised->mesh.positions.size());
  for (std::size_t i = 0; i < raised->mesh.positions.size(); ++i) {
    EXPECT_EQ(raised->mesh.positions[i].z, at_zero->mesh.positions[i].z + 3);
    EXPECT_EQ(raised->mesh.normals[i], at_zero->mesh.normals[i]);
  }
  EXPECT_TRUE(raised->folds.empty());
}

}  // namespace
}  // namespace orchid

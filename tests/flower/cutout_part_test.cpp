// A cutout part: cut from its outline, laid flat on its plane, facing the viewer.
#include "flower/cutout_part.h"

#include <gtest/gtest.h>

#include "documents.h"
#include "mesh_checks.h"

namespace orchid {
namespace {

const char* kSquare = R"({"format": "orchid/1", "head": [0, 0], "components": [
  {"id": "q", "kind": "cutout", "outline": [[5, -3], [25, -3], [25, 3], [5, 3]], "detail": 1}]})";

TEST(CutoutPart, GivesEveryVertexAUnitNormalTowardTheViewerAndAUvInTheUnitSquare) {
  Problems problems;
  auto doc = test::read(kSquare, problems);
  ASSERT_TRUE(doc);
  auto part = build_cutout_part(*doc, doc->components[0], {}, 2.5, {}, problems);
  ASSERT_TRUE(part);
  const Mesh3& m = part->mesh;
  ASSERT_EQ(m.normals.size(), m.positions.size());
  ASSERT_EQ(m.uvs.size(), m.positions.size());
  for (std::size_t i = 0; i < m.positions.size(); ++i) {
    EXPECT_EQ(m.normals[i], (Vec3{0, 0, 1}));
    EXPECT_EQ(m.positions[i].z, 2.5);  // on its plane
    EXPECT_GE(m.uvs[i].x, 0);
    EXPECT_LE(m.uvs[i].x, 1);
    EXPECT_GE(m.uvs[i].y, 0);
    EXPECT_LE(m.uvs[i].y, 1);
  }
  EXPECT_TRUE(test::is_manifold_disk(part->flat));
  EXPECT_EQ(part->surface, SurfaceKind::Cutout);
  EXPECT_FALSE(part->analysis.axes.empty());
  EXPECT_TRUE(part->folds.empty());
}

}  // namespace
}  // namespace orchid

// Folding a part: the fixed side stays, children are carried by their parents, whatever
// order the folds and creases are listed in.
#include "sculpt/fold_part.h"

#include <gtest/gtest.h>

#include <cmath>

#include "documents.h"
#include "flower/layers.h"

namespace orchid {
namespace {

using test::kLobes;
using test::with_ops;

TEST(FoldPart, FoldsTheSmallestAreaUnderThePointAndLeavesTheRestFlat) {
  Problems problems;
  auto flower = with_ops(kLobes, R"({"fold": {"component": "t", "at": [20, 0], "angle": 60}})", problems);
  ASSERT_TRUE(flower) << format_problem(problems.list().at(0));
  const Part& part = flower->parts[0];
  ASSERT_EQ(part.folds.size(), 1u);
  const double plane = kLayerGapMetres / 0.001 * default_layer(ComponentKind::Cutout);
  double lifted = 0;
  for (std::size_t i = 0; i < part.flat.vertices.size(); ++i) {
    const Vec2 p = part.flat.vertices[i];
    if (p.x < 13.9) {
      EXPECT_EQ(part.mesh.positions[i], (Vec3{p.x, p.y, plane}));  // the fixed side never moves
    }
    if (p.x > 15) lifted = std::max(lifted, part.mesh.positions[i].z - plane);
  }
  EXPECT_GT(lifted, 3);  // the small lobe lifts toward the viewer
  EXPECT_GT(part.folds[0].stretch_linear, part.folds[0].stretch_isometric);
}

TEST(FoldPart, FoldsChildrenBeforeParentsWhateverTheirOrder) {
  Problems p1, p2;
  const std::string parent = R"({"fold": {"component": "t", "at": [9, 0], "angle": 30}})";
  const std::string child = R"({"fold": {"component": "t", "at": [20, 0], "angle": 45}})";
  auto a = with_ops(kLobes, parent + "," + child, p1), b = with_ops(kLobes, child + "," + parent, p2);
  ASSERT_TRUE(a && b);
  const Part& part = a->parts[0];
  ASSERT_EQ(part.folds.size(), 2u);
  const FoldSites sites = fold_sites(part);
  EXPECT_EQ(sites.areas[static_cast<std::size_t>(part.folds[0].area)].parent, part.folds[1].area);  // child first
  for (std::size_t i = 0; i < a->parts[0].mesh.positions.size(); ++i)
    EXPECT_NEAR(length(a->parts[0].mesh.positions[i] - b->parts[0].mesh.positions[i]), 0, 1e-12);
}

double worst_final_stretch(const Part& part) {
  double worst = 0;
  for (const Triangle& t : part.flat.triangles)
    for (int k = 0; k < 3; ++k) {
      const auto a = t[k], b = t[(k + 1) % 3];
      worst = std::max(worst, std::fabs(length(part.mesh.positions[b] - part.mesh.positions[a]) /
                                            distance(part.flat.vertices[a], part.flat.vertices[b]) - 1));
    }
  return worst;
}

TEST(FoldPart, NestsCreasesWithFoldsWhateverTheOrder) {
  // A crease across the middle lobe, a fold of the lobe beyond it and of the whole right
  // side: however they are listed, the child folds first and its holder carries it.
  const std::string parent = R"({"fold": {"component": "t", "at": [9, 0.5], "angle": 90, "law": "isometric"}})";
  const std::string child = R"({"fold": {"component": "t", "at": [20, 0], "angle": 90, "law": "isometric"}})";
  const std::string crease = R"({"crease": {"component": "t", "line": [[9, -6], [9, 6]], "side": [12, 0], "angle": 40}})";
  Problems p1, p2;
  auto a = with_ops(kLobes, parent + "," + child + "," + crease, p1), b = with_ops(kLobes, crease + "," + child + "," + parent, p2);
  ASSERT_TRUE(a && b);
  EXPECT_LT(worst_final_stretch(a->parts[0]), 0.1);  // no tear; what is left is the hinge's row of triangles
  for (std::size_t i = 0; i < a->parts[0].mesh.positions.size(); ++i)
    ASSERT_NEAR(length(a->parts[0].mesh.positions[i] - b->parts[0].mesh.positions[i]), 0, 1e-9);
}

TEST(FoldPart, RecordsEachFoldWithItsOperationAndLeavesThePartAloneWhenItCannot) {
  Problems problems;
  auto plain = with_ops(kLobes, "", problems);
  auto doc = test::read(std::string(kLobes) + R"({"fold": {"component": "t", "at": [20, 0], "angle": 45}},
    {"fold": {"component": "t", "at": [50, 0], "angle": 45}}]})", problems);
  ASSERT_TRUE(plain && doc);
  Part part = plain->parts[0];
  EXPECT_TRUE(fold_part(part, {}, 0, problems, true));  // nothing to do
  EXPECT_EQ(part.mesh.normals, plain->parts[0].mesh.normals);
  EXPECT_FALSE(fold_part(part, {{3, &doc->operations[0]}, {4, &doc->operations[1]}}, 0, problems, true));
  EXPECT_EQ(part.mesh.positions, plain->parts[0].mesh.positions);
  EXPECT_TRUE(part.folds.empty());
  ASSERT_TRUE(fold_part(part, {{3, &doc->operations[0]}}, 0, problems, false));
  ASSERT_EQ(part.folds.size(), 1u);
  EXPECT_EQ(part.folds[0].operation, 3u);
  EXPECT_FALSE(part.folds[0].crease);
  EXPECT_NEAR(part.folds[0].angle_degrees, 45, 1e-12);
  EXPECT_EQ(part.folds[0].stretch_linear, 0);  // not asked for
}

}  // namespace
}  // namespace orchid

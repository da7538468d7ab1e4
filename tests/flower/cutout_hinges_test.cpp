// Hinges as mesh edges (sculpture paper sections 6.4 and 9): a rigid fold or crease of a
// cutout turns the sheet about a row of its edges, so no edge stretches.
#include <gtest/gtest.h>

#include <cmath>
#include <string>

#include "documents.h"
#include "sculpt/fold_stretch.h"

namespace orchid {
namespace {

std::string card(const std::string& ops) {
  return std::string(R"({"format": "orchid/1", "components": [
    {"id": "c", "kind": "cutout", "snap": false, "outline": [[0, 0], [20, 0], [20, 10], [0, 10]]}],
    "operations": [)") + ops + "]}";
}

std::string mitten(const std::string& ops) {
  return std::string(R"({"format": "orchid/1", "components": [
    {"id": "m", "kind": "cutout", "detail": 0.8, "snap": false, "outline": [[0, 0], [6, -0.5], [11, 0.5], [13, 5],
      [13.5, 12], [13, 20], [11, 26], [7, 29], [2, 29.5], [-3, 28], [-6, 24], [-7, 18], [-7.5, 14], [-10, 16.5],
      [-14, 18.5], [-17, 17.5], [-17.5, 14.5], [-15, 10.5], [-11, 6], [-8, 2.5], [-4, 0.5]]}],
    "operations": [)") + ops + "]}";
}

// The worst |3D edge / flat edge - 1| over the part's mesh as folded by all its
// operations (the sharp edges' copies come after the flat layout's vertices).
double final_stretch(const Part& part) { return worst_stretch(part.flat, part.mesh.positions); }

const Part& built(const std::string& text, std::optional<Flower>& flower) {
  Problems problems;
  flower = test::build(text, problems);
  if (!flower) ADD_FAILURE() << format_problem(problems.list().at(0));
  return flower->parts.at(0);
}

TEST(CutoutHinges, ARectangleCreasedAt90DegreesDoesNotStretch) {
  std::optional<Flower> f;
  const Part& part = built(card(R"({"crease": {"component": "c", "line": [[11, -2], [14, 12]], "side": [17, 5], "angle": 90}})"), f);
  ASSERT_EQ(part.folds.size(), 1u);
  EXPECT_LT(part.folds[0].stretch_linear, 1e-3);  // was 0.238 with the hinge across triangles
  EXPECT_LT(part.folds[0].stretch_isometric, 1e-3);
  EXPECT_LT(final_stretch(part), 1e-3);
}

TEST(CutoutHinges, ACreaseThroughRingVerticesDoesNotStretchEither) {
  std::optional<Flower> f;
  const Part& part = built(card(R"({"crease": {"component": "c", "line": [[10, -2], [10, 12]], "side": [17, 5], "angle": 90}})"), f);
  EXPECT_LT(final_stretch(part), 1e-3);
}

TEST(CutoutHinges, TheMittensThumbFoldedRigidlyAt90DegreesDoesNotStretch) {
  std::optional<Flower> f;
  const Part& part = built(mitten(R"({"fold": {"component": "m", "at": [-14, 15], "angle": 90, "rigidity": 1}})"), f);
  ASSERT_EQ(part.folds.size(), 1u);
  EXPECT_LT(part.folds[0].stretch_linear, 1e-3);  // was 0.286
  EXPECT_LT(final_stretch(part), 1e-3);
  // The thumb did turn: some vertex stands 4 mm off the sheet.
  double lifted = 0;
  for (const Vec3& p : part.mesh.positions) lifted = std::max(lifted, p.z);
  EXPECT_GT(lifted - part.mesh.positions[0].z, 4);
}

TEST(CutoutHinges, NestedRigidFoldsAndACreaseDoNotStretch) {
  // The lobes: a child area, its parent, and a crease across the body.
  std::optional<Flower> f;
  const Part& part = built(std::string(test::kLobes) +
                               R"({"fold": {"component": "t", "at": [20, 0], "angle": 90, "rigidity": 1}},
      {"fold": {"component": "t", "at": [9, 0.5], "angle": 60, "rigidity": 1}},
      {"crease": {"component": "t", "line": [[-12, -12], [-12, 12]], "side": [-16, 0], "angle": -90}}]})",
                           f);
  ASSERT_EQ(part.folds.size(), 3u);
  for (const FoldRecord& r : part.folds) EXPECT_LT(r.stretch_linear, 1e-3) << "operation " << r.operation;
  EXPECT_LT(final_stretch(part), 1e-3);
}

TEST(CutoutHinges, Eq1StillStretchesTheSheetByDesign) {
  std::optional<Flower> f;
  const Part& part = built(mitten(R"({"fold": {"component": "m", "at": [-14, 15], "angle": 90}})"), f);
  ASSERT_EQ(part.folds.size(), 1u);
  EXPECT_GT(part.folds[0].stretch_linear, 0.01);
  EXPECT_LT(part.folds[0].stretch_isometric, part.folds[0].stretch_linear);
}

TEST(CutoutHinges, TheRingKeepsItsNumberingWhenACreaseSplitsItsEdges) {
  std::optional<Flower> a, b;
  const Part& plain = built(card(""), a);
  const Part& creased = built(card(R"({"crease": {"component": "c", "line": [[11, -2], [14, 12]], "side": [17, 5], "angle": 0}})"), b);
  ASSERT_EQ(plain.flat.boundary_count, creased.flat.boundary_count);
  for (std::size_t i = 0; i < plain.flat.boundary_count; ++i) EXPECT_EQ(plain.flat.vertices[i], creased.flat.vertices[i]);
  // The crease's ends split the long edges, after the ring.
  int on_long_edges = 0;
  for (std::size_t i = creased.flat.boundary_count; i < creased.flat.vertices.size(); ++i)
    on_long_edges += creased.flat.vertices[i].y == 0 || std::fabs(creased.flat.vertices[i].y - 10) < 1e-9;
  EXPECT_EQ(on_long_edges, 2);
}

TEST(CutoutHinges, TheSameLineCreasedTwiceIsOneHingeAndDoesNotStretch) {
  // As two overlapping constraints the triangulation refused both, and the part lost
  // every hinge: 0.29 for each crease.
  std::optional<Flower> f;
  const std::string crease = R"({"crease": {"component": "c", "line": [[5, -1], [5, 11]], "side": [2, 5], "angle": 45}})";
  const std::string back = R"({"crease": {"component": "c", "line": [[5, 11], [5, -1]], "side": [2, 5], "angle": 45}})";
  const Part& part = built(card(crease + ", " + back), f);
  ASSERT_EQ(part.folds.size(), 2u);
  for (const FoldRecord& r : part.folds) EXPECT_LT(r.stretch_linear, 1e-3);
  EXPECT_LT(final_stretch(part), 1e-3);
}

}  // namespace
}  // namespace orchid

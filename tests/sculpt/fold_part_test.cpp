// Folding a part: the fixed side stays, children are carried by their parents, whatever
// order the folds and creases are listed in.
#include "sculpt/fold_part.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <string>
#include <vector>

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

// A cutout "c" of `outline` (head at `head`, unsnapped), open at its operations.
std::string open_cutout(const std::vector<Vec2>& outline, Vec2 head, double detail) {
  std::string text = "{\"format\": \"orchid/1\", \"head\": [" + std::to_string(head.x) + ", " + std::to_string(head.y) +
                     "], \"components\": [{\"id\": \"c\", \"kind\": \"cutout\", \"snap\": false, \"detail\": " +
                     std::to_string(detail) + ", \"outline\": [";
  for (std::size_t i = 0; i < outline.size(); ++i)
    text += (i ? ", [" : "[") + std::to_string(outline[i].x) + ", " + std::to_string(outline[i].y) + "]";
  return text + "]}], \"operations\": [";
}

// samples/cutouts/oval.json's shape: 36 by 16, its head at the centre.
std::string open_oval() {
  std::vector<Vec2> oval;
  for (int i = 0; i < 72; ++i) oval.push_back({18 * std::cos(i * M_PI / 36), 8 * std::sin(i * M_PI / 36)});
  return open_cutout(oval, {0, 0}, 1.0);
}

// The signed distance of p from the default axis of `part`, positive on the side that folds.
double beyond_default_axis(const Part& part, Vec2 p) {
  const FoldAxis& axis = part.analysis.axes.at(0);
  const Vec2 along = axis.to - axis.from;
  return part.analysis.areas.at(0).side * cross(along, p - axis.from) / length(along);
}

TEST(FoldPart, FoldsTheDefaultSideTowardTheFarthestPointAndLeavesTheOtherFlat) {
  // Issue 11: the oval folded at [5, 0] by 60 degrees used to curl into an S (both halves
  // turned); now the half toward (18, 0) turns by Eq. 1 and the other half keeps its z.
  Problems problems;
  auto flower = with_ops(open_oval(), R"({"fold": {"component": "c", "at": [5, 0], "angle": 60}})", problems);
  ASSERT_TRUE(flower) << format_problem(problems.list().at(0));
  const Part& part = flower->parts[0];
  ASSERT_EQ(part.analysis.axes.at(0).kind, FoldAxis::Kind::Default);
  const double plane = kLayerGapMetres / 0.001 * default_layer(ComponentKind::Cutout);
  double dmax = 0;
  for (Vec2 p : part.flat.vertices) dmax = std::max(dmax, beyond_default_axis(part, p));
  std::size_t stayed = 0, lifted = 0;
  for (std::size_t i = 0; i < part.flat.vertices.size(); ++i) {
    const Vec2 p = part.flat.vertices[i];
    const double r = beyond_default_axis(part, p);
    if (r <= 0) {
      EXPECT_EQ(part.mesh.positions[i], (Vec3{p.x, p.y, plane})) << i;  // the other side stays flat
      ++stayed;
    } else {
      EXPECT_NEAR(part.mesh.positions[i].z - plane, r * std::sin(M_PI / 3 * r / dmax), 1e-9) << i;  // Eq. 1
      ++lifted;
    }
  }
  EXPECT_GT(stayed, part.flat.vertices.size() / 3);
  EXPECT_GT(lifted, part.flat.vertices.size() / 3);
  EXPECT_GT(dmax, 17);  // the lifted half reaches the oval's end
}

TEST(FoldPart, RefusesADefaultFoldPickedOnTheSideThatStays) {
  const Problem p = test::only(open_oval(), R"({"fold": {"component": "c", "at": [-5, 0], "angle": 60}})");
  EXPECT_NE(p.message.find("\"at\" (-5, 0) is on the side of the default fold axis that stays"), std::string::npos)
      << p.message;
  EXPECT_NE(p.message.find("pick a point on the other side of the axis"), std::string::npos) << p.message;
  EXPECT_EQ(p.component, "c");
  EXPECT_GT(p.line, 0u);
}

TEST(FoldPart, FoldsEveryPieceBeyondADefaultAxisThatCrossesTheOutlineFourTimes) {
  // A strip bent into a C (radii 9 and 10, open toward +x, from 30 to 330 degrees) with
  // the head inside it at (-5, 0): no junction and no neck, so the default axis; it runs
  // through the inner edge at (-9, 0), orthogonal to the way to the upper tip, and
  // crosses the strip twice below that, so both arms lie beyond it and turn, as a sheet
  // folded along a straight line turns all of it beyond the line.
  std::vector<Vec2> c;
  for (int i = 0; i <= 60; ++i) c.push_back({10 * std::cos((30 + 5 * i) * M_PI / 180), 10 * std::sin((30 + 5 * i) * M_PI / 180)});
  for (int i = 60; i >= 0; --i) c.push_back({9 * std::cos((30 + 5 * i) * M_PI / 180), 9 * std::sin((30 + 5 * i) * M_PI / 180)});
  Problems problems;
  auto flower = with_ops(open_cutout(c, {-5, 0}, 0.5), R"({"fold": {"component": "c", "at": [8, 4.8], "angle": 50}})", problems);
  ASSERT_TRUE(flower) << format_problem(problems.list().at(0));
  const Part& part = flower->parts[0];
  ASSERT_EQ(part.analysis.axes.size(), 1u);
  ASSERT_EQ(part.analysis.axes[0].kind, FoldAxis::Kind::Default);
  const double plane = kLayerGapMetres / 0.001 * default_layer(ComponentKind::Cutout);
  double upper = 0, lower = 0;
  for (std::size_t i = 0; i < part.flat.vertices.size(); ++i) {
    const Vec2 p = part.flat.vertices[i];
    if (beyond_default_axis(part, p) <= 0) {
      EXPECT_EQ(part.mesh.positions[i], (Vec3{p.x, p.y, plane})) << i;
    } else if (p.x > 5) {
      (p.y > 0 ? upper : lower) = std::max(p.y > 0 ? upper : lower, part.mesh.positions[i].z - plane);
    }
  }
  EXPECT_GT(upper, 3);  // the arm holding "at"
  EXPECT_GT(lower, 3);  // and the other, beyond the line too
  // The piece at the back of the C, between the crossings, stays.
  const auto back = std::find_if(part.flat.vertices.begin(), part.flat.vertices.end(),
                                 [](Vec2 p) { return distance(p, {-9.5, -3}) < 0.6; });
  ASSERT_NE(back, part.flat.vertices.end());
  EXPECT_LE(beyond_default_axis(part, *back), 0);
}

}  // namespace
}  // namespace orchid

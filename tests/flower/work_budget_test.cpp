// The command's work budget: refused up front with the number and the budget, at the
// component that asks most; a document just under each budget builds.
#include "flower/work_budget.h"

#include <gtest/gtest.h>

#include <cmath>
#include <string>

#include "documents.h"

namespace orchid {
namespace {

using test::only;

// `n` cutouts `side` wide and `height` high (square by default) at `detail`, and `ops`
// rotations of the first.
std::string squares(int n, double side, double detail, int ops = 0, double height = 0) {
  std::string s = R"({"format": "orchid/1", "components": [)";
  for (int i = 0; i < n; ++i) {
    const std::string x0 = std::to_string(i * 2 * side), x1 = std::to_string(i * 2 * side + side),
                      y = std::to_string(height > 0 ? height : side);
    s += std::string(i ? ", " : "") + R"({"id": "s)" + std::to_string(i) + R"(", "kind": "cutout", "detail": )" +
         std::to_string(detail) + R"(, "outline": [[)" + x0 + ", 0], [" + x1 + ", 0], [" + x1 + ", " + y + "], [" + x0 +
         ", " + y + "]]}";
  }
  s += R"(], "operations": [)";
  for (int i = 0; i < ops; ++i) s += std::string(i ? ", " : "") + R"({"rotate": {"component": "s0", "yaw": 1}})";
  return s + "]}";
}

TEST(WorkBudget, EstimatesACutoutFromItsOutlineAndLattice) {
  Problems problems;
  auto doc = test::read(squares(1, 10, 1), problems);
  ASSERT_TRUE(doc);
  const WorkEstimate w = estimate_work(doc->components[0]);
  EXPECT_DOUBLE_EQ(w.points, 40);
  EXPECT_NEAR(w.triangles, 40 + 2 * 100 / (std::sqrt(3.0) / 2), 1e-9);
}

TEST(WorkBudget, EstimatesAProfileLabellumByItsRippleAsItIsBuilt) {
  Problems problems;
  auto doc = test::read(R"({"format": "orchid/1", "components": [{"id": "lip", "kind": "labellum",
    "ripple": {"height": 1, "count": 40}, "profile": [[-8, -3], [0, -20], [8, -3]]}]})",
                        problems);
  ASSERT_TRUE(doc);
  // 320 columns (8 a wave) and 80 rows (2 a wave): 320 * (2 * 80 - 1), not the old fixed 2000.
  EXPECT_DOUBLE_EQ(estimate_work(doc->components[0]).triangles, 320.0 * 159);
}

TEST(WorkBudget, EstimatesAThreeStrokePartByItsStrokesDetailAsItIsBuilt) {
  // A plain lens and a zigzag-edged one: the zigzag's fit takes more rows, counted exactly.
  std::string zigzag = "[[0, 4]";
  for (int k = 0; k <= 16; ++k) zigzag += ", [" + std::to_string(k % 2 ? -10 : -6) + ", " + std::to_string(6 + 2 * k) + "]";
  zigzag += ", [0, 40]]";
  double counted[2];
  int i = 0;
  for (const std::string& left : {std::string("[[0, 4], [-9, 16], [-8, 30], [0, 40]]"), zigzag}) {
    std::string right = left;
    for (std::size_t at = right.find("[-"); at != std::string::npos; at = right.find("[-", at)) right.erase(at + 1, 1);
    const std::string doc = R"({"format": "orchid/1", "components": [{"id": "s", "kind": "sepal", "snap": false,
      "axis": [[0, 4], [0, 40]], "left": )" + left + R"(, "right": )" + right + "}]}";
    Problems problems;
    auto read = test::read(doc, problems);
    ASSERT_TRUE(read);
    auto flower = test::build(doc, problems);
    ASSERT_TRUE(flower) << (problems.size() ? problems.list()[0].message : "");
    counted[i] = estimate_work(read->components[0]).triangles;
    EXPECT_DOUBLE_EQ(counted[i], static_cast<double>(flower->parts.at(0).mesh.triangles.size()));
    ++i;
  }
  EXPECT_GT(counted[1], 2 * counted[0]);
}

TEST(WorkBudget, RefusesTooManyOutlinePointsOverTheWholeDocument) {
  // Eight strips of about 8000 points each, 64000 together.
  const Problem p = only(squares(8, 1999, 0.5, 0, 1));
  EXPECT_NE(p.message.find("the document asks for about 6.4e+04 outline points, more than the budget of 5e+04 for one "
                           "command (this component about 8e+03)"),
            std::string::npos)
      << p.message;
  EXPECT_EQ(p.component, "s0");
}

TEST(WorkBudget, RefusesTooManyTrianglesBeforeAnyIsMade) {
  // Two parts of about 6e5 triangles each: each within its own lattice limit.
  const Problem p = only(squares(2, 100, 0.2));
  EXPECT_NE(p.message.find("triangles, more than the budget of 1e+06 for one command"), std::string::npos) << p.message;
}

TEST(WorkBudget, CountsTheTrianglesEveryOperationMovesAgain) {
  Problems problems;
  // One part of about 2.3e4 triangles posed 50 times is about 1.2e6.
  EXPECT_FALSE(test::build(squares(1, 100, 1, 50), problems));
  ASSERT_EQ(problems.size(), 1u);
  EXPECT_NE(problems.list()[0].message.find("triangles, more than the budget"), std::string::npos);
  Problems fewer;
  EXPECT_TRUE(test::build(squares(1, 100, 1, 5), fewer));  // just under: 1.4e5
}

TEST(WorkBudget, RefusesTooManyOperationsOverTheDocumentAndItsFiles) {
  Problems problems;
  auto doc = test::read(squares(1, 10, 1, 3), problems);
  ASSERT_TRUE(doc);
  BuildLimits limits;
  limits.max_operations = 2;
  EXPECT_FALSE(build_flower(*doc, problems, limits));
  ASSERT_EQ(problems.size(), 1u);
  EXPECT_NE(problems.list()[0].message.find("have 3 operations, more than the budget of 2 for one command"),
            std::string::npos);
  Problems ok;
  limits.max_operations = 3;
  EXPECT_TRUE(build_flower(*doc, ok, limits));
}

TEST(WorkBudget, KeepsAPartsOwnLimitMessageWhenOnePartIsAbsurd) {
  EXPECT_NE(only(squares(1, 40, 1e-5)).message.find("points on the outline, more than the limit of 2000000"),
            std::string::npos);
}

TEST(WorkBudget, GivesANearCollinearSliverAtMostTheDefaultPointsAndBuildsIt) {
  // The root of its area / 12 would put 480000 points on it; fold analysis is quadratic there.
  Problems problems;
  auto flower = test::build(R"({"format": "orchid/1", "components": [
    {"id": "s", "kind": "cutout", "outline": [[0, 0], [10, 1e-7], [20, 0]]}]})", problems);
  ASSERT_TRUE(flower) << format_problem(problems.list().at(0));
  EXPECT_LE(flower->parts[0].mesh.positions.size(), 1100u);
}

// A 20 mm square creased `creases` times across, each line of 256 points on a straight
// line (so each is cheap to build, yet counts its 255 segments).
std::string creased_square(int creases) {
  std::string s = R"({"format": "orchid/1", "components": [{"id": "sq", "kind": "cutout", "detail": 1,)"
                  R"( "outline": [[0, 0], [20, 0], [20, 20], [0, 20]]}], "operations": [)";
  for (int k = 0; k < creases; ++k) {
    const std::string y = std::to_string(1 + 2 * k);
    s += std::string(k ? ", " : "") + R"({"crease": {"component": "sq", "side": [10, 19.5], "angle": 5, "line": [)";
    for (int i = 0; i < 256; ++i) s += std::string(i ? ", " : "") + "[" + std::to_string(-1 + 22.0 * i / 255) + ", " + y + "]";
    s += "]}}";
  }
  return s + "]}";
}

TEST(WorkBudget, RefusesMoreHingeSegmentsThanOnePartMayHaveAtTheOperationPastIt) {
  const Problem p = only(creased_square(9));  // 9 x 255 segments, past 2048 at the ninth
  EXPECT_NE(p.message.find("turn about 2295 hinge segments so far, more than the budget of 2048 for one part"),
            std::string::npos)
      << p.message;
  Problems fewer;
  EXPECT_TRUE(test::build(creased_square(8), fewer)) << (fewer.size() ? fewer.list()[0].message : "");
}

TEST(WorkBudget, CountsTheTrianglesALongCreaseAddsToItsPart) {
  // One crease zigzagging along a 10 m strip in 100 lanes: 100 x 10 m of hinge at a
  // spacing of about 1 mm, 2e6 more triangles, though only 200 segments.
  std::string line = "[[-1, 0.02]";
  for (int k = 1; k < 100; ++k) {
    const std::string y = std::to_string(0.02 + 0.048 * k), far = k % 2 ? "9999" : "1";
    line += ", [" + std::string(k % 2 ? "9999" : "1") + ", " + std::to_string(0.02 + 0.048 * (k - 1)) + "], [" + far +
            ", " + y + "]";
  }
  line += ", [10001, 4.9]]";
  const std::string doc = R"({"format": "orchid/1", "components": [{"id": "s", "kind": "cutout", "detail": 1,)"
                          R"( "snap": false, "outline": [[0, 0], [10000, 0], [10000, 5], [0, 5]]}], "operations": [)"
                          R"({"crease": {"component": "s", "side": [5000, 4.99], "angle": 5, "line": )" + line + "}}]}";
  const Problem p = only(doc);
  EXPECT_NE(p.message.find("triangles, more than the budget of 1e+06 for one command"), std::string::npos) << p.message;
}

}  // namespace
}  // namespace orchid

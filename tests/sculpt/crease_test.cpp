// Creases: a line that cuts the outline in two, the piece holding "side" a hinge.
#include "sculpt/crease.h"

#include <gtest/gtest.h>

#include "documents.h"
#include "geometry/polyline.h"
#include "shapes.h"

namespace orchid {
namespace {

using test::kLobes;
using test::only;

// The crease operation of a document about a part "u".
std::optional<Document> crease_document(const std::string& crease, Problems& problems) {
  return test::read(R"({"format": "orchid/1", "components": [{"id": "u", "kind": "cutout",
    "outline": [[0,0],[10,0],[10,10],[0,10]]}], "operations": [{"crease": )" + crease + "}]}",
                    problems);
}

TEST(Crease, RefusesALineThatDoesNotCutThePartInTwo) {
  EXPECT_NE(only(kLobes, R"({"crease": {"component": "t", "line": [[16, -0.5], [16, 0.5]], "side": [20, 0], "angle": 30}})")
                .message.find("does not cut the outline in two"),
            std::string::npos);
  EXPECT_NE(only(kLobes, R"({"crease": {"component": "t", "line": [[16, -9], [16, 9]], "side": [40, 0], "angle": 30}})")
                .message.find("outside the outline"),
            std::string::npos);
}

TEST(Crease, RefusesALineThatCrossesTheOutlineFourTimesAtTheLine) {
  // Across both arms of a U.
  const std::vector<Vec2> u{{-10, -10}, {10, -10}, {10, 10}, {5, 10}, {5, -5}, {-5, -5}, {-5, 10}, {-10, 10}};
  Problems problems;
  auto doc = crease_document(R"({"component": "u", "line": [[-12, 8], [12, 8]], "side": [8, 8], "angle": 30})", problems);
  ASSERT_TRUE(doc);
  const Operation& op = doc->operations[0];
  EXPECT_FALSE(make_crease(op, std::get<CreaseOp>(op.action), u, problems));
  ASSERT_EQ(problems.size(), 1u);
  const Problem& p = problems.list()[0];
  EXPECT_EQ(p.message,
            "the crease does not cut the outline in two (it crosses the outline 4 times; draw it from outside the part, "
            "across it, to outside again)");
  EXPECT_EQ(p.component, "u");
  EXPECT_EQ(p.line, 2u);
  EXPECT_EQ(p.column, 102u);  // at the line's points
}

TEST(Crease, RefusesCreasesThatCrossAGapOrOnlyTouchACorner) {
  // Across the gap between two arms the line meets the outline twice but runs outside.
  const char* u = R"({"format": "orchid/1", "components": [{"id": "u", "kind": "cutout", "detail": 0.6,
    "outline": [[-10,-10],[10,-10],[10,10],[5,10],[5,-5],[-5,-5],[-5,10],[-10,10]]}], "operations": [
    {"crease": {"component": "u", "line": [[-7, 8], [7, 8]], "side": [8, 8], "angle": 30}}]})";
  EXPECT_NE(only(u).message.find("runs outside the part"), std::string::npos);
  // Through one corner of a square and out: one crossing, not two.
  const char* corner = R"({"format": "orchid/1", "components": [{"id": "q", "kind": "cutout",
    "outline": [[0,0],[10,0],[10,10],[0,10]]}], "operations": [
    {"crease": {"component": "q", "line": [[5, 15], [15, 5]], "side": [5, 5], "angle": 30}}]})";
  EXPECT_NE(only(corner).message.find("crosses the outline 1 times"), std::string::npos);
}

TEST(Crease, CutsASquareIntoTwoPiecesAndLiftsTheOneHoldingTheSide) {
  Problems problems;
  auto doc = crease_document(R"({"component": "u", "line": [[4, -5], [4, 15]], "side": [8, 5], "angle": 30})", problems);
  ASSERT_TRUE(doc);
  const Operation& op = doc->operations[0];
  const auto crease = make_crease(op, std::get<CreaseOp>(op.action), test::rectangle(10, 10), problems);
  ASSERT_TRUE(crease) << format_problem(problems.list().at(0));
  EXPECT_EQ(crease->axis.kind, FoldAxis::Kind::Crease);
  EXPECT_EQ(crease->axis.from, (Vec2{4, 0}));  // in order along the line
  EXPECT_EQ(crease->axis.to, (Vec2{4, 10}));
  EXPECT_NEAR(crease->pieces[0].area + crease->pieces[1].area, 100, 1e-9);
  const FoldableArea& lifted = crease->pieces[crease->lifted];
  EXPECT_NEAR(lifted.area, 60, 1e-9);
  EXPECT_TRUE(point_in_ring(lifted.polygon, {8, 5}));
  EXPECT_FALSE(point_in_ring(crease->pieces[1 - crease->lifted].polygon, {8, 5}));
}

// The one problem make_crease gives the square "u" of crease_document for `crease`.
Problem crease_problem(const std::string& crease) {
  Problems problems;
  auto doc = crease_document(crease, problems);
  EXPECT_TRUE(doc);
  if (!doc) return {};
  const Operation& op = doc->operations[0];
  EXPECT_FALSE(make_crease(op, std::get<CreaseOp>(op.action), test::rectangle(10, 10), problems));
  EXPECT_EQ(problems.size(), 1u);
  return problems.size() ? problems.list()[0] : Problem{};
}

TEST(Crease, ClipsACurvedLineToThePartInItsOrderAndClosesEachPieceAlongIt) {
  Problems problems;
  auto doc = crease_document(R"({"component": "u", "line": [[-4, 1], [5, 7], [14, 1]], "side": [5, 9], "angle": 30})",
                             problems);
  ASSERT_TRUE(doc);
  const Operation& op = doc->operations[0];
  const auto crease = make_crease(op, std::get<CreaseOp>(op.action), test::rectangle(10, 10), problems);
  ASSERT_TRUE(crease) << format_problem(problems.list().at(0));
  EXPECT_TRUE(is_curved(*crease));
  const std::vector<Vec2> hinge = crease_hinge(*crease);
  ASSERT_EQ(hinge.size(), 3u);  // from the first crossing, through the bend, to the second
  EXPECT_NEAR(hinge[0].x, 0, 1e-12);
  EXPECT_NEAR(hinge[0].y, 1 + 4 * 6.0 / 9, 1e-12);
  EXPECT_EQ(hinge[1], (Vec2{5, 7}));
  EXPECT_NEAR(hinge[2].x, 10, 1e-12);
  EXPECT_NEAR(hinge[2].y, 1 + 4 * 6.0 / 9, 1e-12);
  EXPECT_EQ(crease->axis.from, hinge.front());
  EXPECT_EQ(crease->axis.to, hinge.back());
  // The pieces meet along the bent line: the piece above it is the square's top less
  // the triangle the bend pushes up.
  const double top = 10 * (10 - hinge[0].y) - 0.5 * 10 * (7 - hinge[0].y);
  const FoldableArea& lifted = crease->pieces[crease->lifted];
  EXPECT_NEAR(lifted.area, top, 1e-9);
  EXPECT_NEAR(crease->pieces[0].area + crease->pieces[1].area, 100, 1e-9);
  EXPECT_TRUE(point_in_ring(lifted.polygon, {5, 9}));
  EXPECT_FALSE(point_in_ring(lifted.polygon, {5, 6.5}));  // under the bend: the other piece
  EXPECT_TRUE(point_in_ring(crease->pieces[1 - crease->lifted].polygon, {5, 6.5}));
}

TEST(Crease, RefusesACurvedLineThatLeavesAndReentersThePartAtTheLine) {
  // Up out of the top edge and back in: four crossings.
  const Problem p = crease_problem(
      R"({"component": "u", "line": [[-2, 5], [4, 5], [4, 12], [6, 12], [6, 5], [12, 5]], "side": [5, 2], "angle": 30})");
  EXPECT_EQ(p.message,
            "the crease does not cut the outline in two (it crosses the outline 4 times; draw it from outside the part, "
            "across it, to outside again)");
  EXPECT_EQ(p.line, 2u);
  EXPECT_EQ(p.column, 102u);  // at the line's points
}

TEST(Crease, RefusesACurvedLineThatCrossesItselfAtTheLine) {
  const Problem p = crease_problem(
      R"({"component": "u", "line": [[-2, 2], [12, 8], [12, 2], [-2, 8]], "side": [5, 9], "angle": 30})");
  EXPECT_EQ(p.message, "the crease crosses itself (its segments 1 and 3 meet); draw it without a loop");
  EXPECT_EQ(p.line, 2u);
  EXPECT_EQ(p.column, 102u);
  // Doubling back on itself counts too.
  EXPECT_NE(crease_problem(R"({"component": "u", "line": [[-2, 5], [12, 5], [6, 5]], "side": [5, 9], "angle": 30})")
                .message.find("crosses itself (its segments 1 and 2 meet)"),
            std::string::npos);
}

TEST(Crease, RefusesACurvedLineThatEndsInsideThePart) {
  EXPECT_NE(crease_problem(R"({"component": "u", "line": [[-2, 5], [5, 6], [8, 5]], "side": [5, 9], "angle": 30})")
                .message.find("crosses the outline 1 times"),
            std::string::npos);
}

TEST(Crease, LiftsTheSideAsAHingeAndLeavesTheFoldAnalysisAsTheCutoutMadeIt) {
  Problems problems;
  auto plain = test::with_ops(kLobes, "", problems);
  auto flower = test::with_ops(kLobes, R"({"crease": {"component": "t", "line": [[16, -9], [16, 9]], "side": [20, 0], "angle": 90}})", problems);
  ASSERT_TRUE(plain && flower) << format_problem(problems.list().at(0));
  const Part& part = flower->parts[0];
  ASSERT_EQ(part.creases.size(), 1u);
  EXPECT_EQ(part.creases[0].axis.kind, FoldAxis::Kind::Crease);
  EXPECT_EQ(part.analysis.axes.size(), plain->parts[0].analysis.axes.size());
  EXPECT_EQ(part.analysis.areas.size(), plain->parts[0].analysis.areas.size());
  for (std::size_t i = 0; i < part.flat.vertices.size(); ++i)
    if (part.flat.vertices[i].x > 16.5) {
      // A 90-degree hinge stands the piece up: x is back on the crease line.
      EXPECT_NEAR(part.mesh.positions[i].x, 16, 1e-9);
    }
}

}  // namespace
}  // namespace orchid

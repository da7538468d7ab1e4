// Joining an outline drawn in several open strokes: any order and direction, small gaps
// closed, and every way of not being one loop refused at its stroke.
#include "document/join_outline.h"

#include <gtest/gtest.h>

#include <cmath>
#include <string>
#include <vector>

#include "document/format_limits.h"

namespace orchid {
namespace {

// A stroke whose point i sits at source offset base + i and whose array at base - 1.
Stroke stroke(std::vector<Vec2> points, std::size_t base) {
  Stroke s;
  s.offset = base - 1;
  for (std::size_t i = 0; i < points.size(); ++i) s.point_offsets.push_back(base + i);
  s.points = std::move(points);
  return s;
}

// The square (0,0)-(10,10) in three strokes: bottom, right, top-and-left.
std::vector<Stroke> square_pieces() {
  return {stroke({{0, 0}, {10, 0}}, 100), stroke({{10, 0}, {10, 10}}, 200), stroke({{10, 10}, {0, 10}, {0, 0}}, 300)};
}

TEST(JoinOutline, JoinsStrokesDrawnEndToEndWithoutRepeatingJoints) {
  Stroke out;
  JoinProblem problem;
  ASSERT_TRUE(join_outline(square_pieces(), out, problem)) << problem.message;
  const std::vector<Vec2> want = {{0, 0}, {10, 0}, {10, 10}, {0, 10}};
  EXPECT_EQ(out.points, want);
  EXPECT_EQ(out.point_offsets, (std::vector<std::size_t>{100, 101, 201, 301}));
  EXPECT_EQ(out.offset, 99u);
}

TEST(JoinOutline, TakesStrokesInAnyOrderAndDirection) {
  // Top-and-left reversed first, then bottom reversed, then right.
  std::vector<Stroke> pieces = {stroke({{0, 0}, {0, 10}, {10, 10}}, 300), stroke({{10, 0}, {0, 0}}, 100),
                                stroke({{10, 0}, {10, 10}}, 200)};
  Stroke out;
  JoinProblem problem;
  ASSERT_TRUE(join_outline(pieces, out, problem)) << problem.message;
  // From stroke 1 as drawn, then the right side backward, then the bottom as drawn.
  const std::vector<Vec2> want = {{0, 0}, {0, 10}, {10, 10}, {10, 0}};
  EXPECT_EQ(out.points, want);
  EXPECT_EQ(out.point_offsets, (std::vector<std::size_t>{300, 301, 302, 200}));
}

TEST(JoinOutline, ClosesGapsUpToTheToleranceWithAChord) {
  const double diagonal = std::sqrt(200.0);
  const double gap = 0.9 * outline_join_tolerance(diagonal);
  std::vector<Stroke> pieces = {stroke({{0, 0}, {10, 0}, {10, 10 - gap}}, 100),
                                stroke({{10, 10}, {0, 10}, {0, gap}}, 200)};
  Stroke out;
  JoinProblem problem;
  ASSERT_TRUE(join_outline(pieces, out, problem)) << problem.message;
  EXPECT_EQ(out.points.size(), 6u);  // both points of each gap kept: the chord joins them
}

TEST(JoinOutline, CutsEndsThatOvershootEachOtherAtTheirCrossing) {
  // The square's bottom-and-right and top-and-left, each end 0.1 past the other stroke
  // (hand-drawn strokes overshoot a joint as often as they fall short of it). Joined
  // end to end they would cross themselves at (10,10) and (0,0).
  std::vector<Stroke> pieces = {stroke({{-0.1, 0}, {10, 0}, {10, 10.1}}, 100),
                                stroke({{10.1, 10}, {0, 10}, {0, -0.1}}, 200)};
  ASSERT_LT(distance(pieces[0].points.back(), pieces[1].points.front()), outline_join_tolerance(std::sqrt(2 * 10.2 * 10.2)));
  Stroke out;
  JoinProblem problem;
  ASSERT_TRUE(join_outline(pieces, out, problem)) << problem.message;
  ASSERT_EQ(out.points.size(), 4u);
  const std::vector<Vec2> want = {{0, 0}, {10, 0}, {10, 10}, {0, 10}};
  for (std::size_t i = 0; i < 4; ++i) {
    EXPECT_NEAR(out.points[i].x, want[i].x, 1e-12) << i;
    EXPECT_NEAR(out.points[i].y, want[i].y, 1e-12) << i;
  }
  // Each kept point keeps its source; a crossing takes its segment's first point's.
  EXPECT_EQ(out.point_offsets, (std::vector<std::size_t>{100, 101, 101, 201}));
  // And its stroke and number there, for messages in the user's strokes.
  EXPECT_EQ(out.joined_stroke, (std::vector<std::size_t>{0, 0, 0, 1}));
  EXPECT_EQ(out.joined_point, (std::vector<std::size_t>{0, 1, 1, 1}));
}

TEST(JoinOutline, CutsASingleStrokeWhoseEndsOvershoot) {
  Stroke out;
  JoinProblem problem;
  // Drawn from just left of the corner (0,0) round to just below it.
  ASSERT_TRUE(join_outline({stroke({{-0.1, 0}, {10, 0}, {10, 10}, {0, 10}, {0, -0.1}}, 10)}, out, problem))
      << problem.message;
  ASSERT_EQ(out.points.size(), 4u);
  EXPECT_NEAR(out.points[0].x, 0.0, 1e-12);
  EXPECT_NEAR(out.points[0].y, 0.0, 1e-12);
  EXPECT_EQ(out.points[1], (Vec2{10, 0}));
  EXPECT_EQ(out.point_offsets, (std::vector<std::size_t>{10, 11, 12, 13}));
  EXPECT_TRUE(out.joined_stroke.empty());  // drawn as one: its numbers are its own
}

TEST(JoinOutline, AStrokeCutToOnePointIsNotCutAgain) {
  // Stroke 2's first segment runs through stroke 1's first point, so the joint at (10, 0)
  // cuts stroke 1 down to that point; its other joint then has no segment to search.
  std::vector<Stroke> pieces = {stroke({{0, 0}, {10, 0}}, 100), stroke({{10, 0.1}, {-10, -0.1}, {0, 0.05}}, 200)};
  Stroke out;
  JoinProblem problem;
  join_outline(pieces, out, problem);  // joined or refused, but within its strokes
  EXPECT_EQ(out.points.size(), out.point_offsets.size());
  EXPECT_EQ(out.points.size(), out.joined_point.size());
}

TEST(JoinOutline, LeavesStrokesThatDoNotCrossAsTheyAre) {
  // Gaps and exact joints: nothing is cut.
  Stroke out;
  JoinProblem problem;
  ASSERT_TRUE(join_outline(square_pieces(), out, problem));
  EXPECT_EQ(out.points.size(), 4u);
}

TEST(JoinOutline, RefusesAGapPastTheToleranceAtTheDanglingEnd) {
  const double gap = 1.1 * outline_join_tolerance(std::sqrt(200.0));
  std::vector<Stroke> pieces = {stroke({{0, 0}, {10, 0}, {10, 10}}, 100), stroke({{10, 10}, {0, 10}, {0, gap}}, 200)};
  Stroke out;
  JoinProblem problem;
  ASSERT_FALSE(join_outline(pieces, out, problem));
  EXPECT_EQ(problem.offset, 100u);  // stroke 1's first point: nothing within reach
  EXPECT_NE(problem.message.find("the first point of stroke 1"), std::string::npos) << problem.message;
  EXPECT_NE(problem.message.find("open"), std::string::npos) << problem.message;
}

TEST(JoinOutline, TheToleranceIsTwoPercentOfTheDiagonal) {
  EXPECT_DOUBLE_EQ(outline_join_tolerance(50), 1.0);
  EXPECT_DOUBLE_EQ(format::kOutlineJoinFraction, 0.02);
}

TEST(JoinOutline, ASingleClosedStrokeIsItself) {
  Stroke out;
  JoinProblem problem;
  ASSERT_TRUE(join_outline({stroke({{0, 0}, {10, 0}, {10, 10}, {0, 10}, {0, 0}}, 10)}, out, problem))
      << problem.message;
  EXPECT_EQ(out.points, (std::vector<Vec2>{{0, 0}, {10, 0}, {10, 10}, {0, 10}}));  // closing point not repeated
  ASSERT_TRUE(join_outline({stroke({{0, 0}, {10, 0}, {10, 10}, {0, 10}, {0, 0.1}}, 10)}, out, problem));
  EXPECT_EQ(out.points.size(), 5u);  // a near miss closed by a chord
}

TEST(JoinOutline, RefusesASingleOpenStroke) {
  Stroke out;
  JoinProblem problem;
  ASSERT_FALSE(join_outline({stroke({{0, 0}, {10, 0}, {10, 10}}, 10)}, out, problem));
  EXPECT_EQ(problem.offset, 12u);
  EXPECT_NE(problem.message.find("one stroke is open"), std::string::npos) << problem.message;
}

TEST(JoinOutline, RefusesThreeEndsMeeting) {
  std::vector<Stroke> pieces = square_pieces();
  pieces.push_back(stroke({{10, 0}, {5, 5}}, 400));  // a fourth stroke from the bottom-right corner
  Stroke out;
  JoinProblem problem;
  ASSERT_FALSE(join_outline(pieces, out, problem));
  EXPECT_EQ(problem.offset, 101u);  // the first end found meeting two others
  EXPECT_NE(problem.message.find("branch"), std::string::npos) << problem.message;
  EXPECT_NE(problem.message.find("stroke 2"), std::string::npos) << problem.message;
  EXPECT_NE(problem.message.find("stroke 4"), std::string::npos) << problem.message;
}

TEST(JoinOutline, RefusesTwoSeparateLoopsAtTheStrokeOffTheFirst) {
  std::vector<Stroke> pieces = {stroke({{0, 0}, {10, 0}, {10, 10}}, 100), stroke({{10, 10}, {0, 10}, {0, 0}}, 200),
                                stroke({{20, 0}, {30, 0}, {30, 10}}, 300), stroke({{30, 10}, {20, 10}, {20, 0}}, 400)};
  Stroke out;
  JoinProblem problem;
  ASSERT_FALSE(join_outline(pieces, out, problem));
  EXPECT_EQ(problem.offset, 299u);
  EXPECT_NE(problem.message.find("separate loops"), std::string::npos) << problem.message;
}

TEST(JoinOutline, RefusesAStrokeClosedByItselfBesideOthers) {
  std::vector<Stroke> pieces = square_pieces();
  pieces.push_back(stroke({{4, 4}, {6, 4}, {6, 6}, {4, 4}}, 400));
  Stroke out;
  JoinProblem problem;
  ASSERT_FALSE(join_outline(pieces, out, problem));
  EXPECT_EQ(problem.offset, 399u);
  EXPECT_NE(problem.message.find("stroke 4"), std::string::npos) << problem.message;
}

TEST(JoinOutline, RefusesAStrokeOfOnePointAndNoStrokesAtAll) {
  std::vector<Stroke> pieces = square_pieces();
  pieces[1] = stroke({{10, 0}}, 200);
  Stroke out;
  JoinProblem problem;
  ASSERT_FALSE(join_outline(pieces, out, problem));
  EXPECT_EQ(problem.offset, 199u);
  EXPECT_NE(problem.message.find("stroke 2 of the outline has 1 point"), std::string::npos) << problem.message;
  ASSERT_FALSE(join_outline({}, out, problem));
  EXPECT_NE(problem.message.find("at least one stroke"), std::string::npos);
}

TEST(JoinOutline, RefusesMoreStrokesThanTheLimitAtTheFirstTooMany) {
  // A polygon of kMaxOutlineStrokes + 1 sides, one stroke each.
  const std::size_t n = format::kMaxOutlineStrokes + 1;
  std::vector<Stroke> pieces;
  for (std::size_t i = 0; i < n; ++i) {
    const double a = 2 * M_PI * i / n, b = 2 * M_PI * (i + 1) / n;
    pieces.push_back(stroke({{std::cos(a), std::sin(a)}, {std::cos(b), std::sin(b)}}, 10 * (i + 1)));
  }
  Stroke out;
  JoinProblem problem;
  ASSERT_FALSE(join_outline(pieces, out, problem));
  EXPECT_EQ(problem.offset, 10 * n - 1);
  EXPECT_NE(problem.message.find("at most"), std::string::npos);
  pieces.pop_back();
  pieces.back().points.back() = pieces.front().points.front();
  EXPECT_TRUE(join_outline(pieces, out, problem)) << problem.message;
}

TEST(JoinOutline, IsTheSameWhateverTheRun) {
  Stroke a, b;
  JoinProblem problem;
  ASSERT_TRUE(join_outline(square_pieces(), a, problem));
  ASSERT_TRUE(join_outline(square_pieces(), b, problem));
  EXPECT_EQ(a.points, b.points);
  EXPECT_EQ(a.point_offsets, b.point_offsets);
}

}  // namespace
}  // namespace orchid

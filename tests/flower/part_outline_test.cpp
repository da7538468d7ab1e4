// A component's outline made ready to build on, or refused where it was drawn.
#include "flower/part_outline.h"

#include <gtest/gtest.h>

#include <cmath>
#include <string>

#include "cgal/ring_is_simple.h"
#include "documents.h"
#include "shapes.h"

namespace orchid {
namespace {

using test::only;

TEST(PartOutline, PlacesASelfCrossingOutlineAtTheOffendingPoint) {
  const Problem p = only(R"({"format": "orchid/1", "components": [
    {"id": "bow", "kind": "cutout",
     "outline": [[0, 0], [4, 4], [4, 0], [0, 4]]}]})");
  EXPECT_EQ(p.component, "bow");
  EXPECT_EQ(p.line, 3u);
  EXPECT_EQ(p.column, 18u);  // point 0
  EXPECT_NE(p.message.find("crosses itself at (2, 2)"), std::string::npos) << p.message;
}

TEST(PartOutline, NamesACrossingOfAJoinedOutlineInTheStrokesAsDrawn) {
  // Stroke 2 (drawn from (10, 10)) dips below stroke 1: its edge from its point 1 crosses
  // stroke 1's first edge. The joined outline's own numbers (0 and 3) are of a polygon the
  // user never drew.
  const Problem p = only(R"({"format": "orchid/1", "components": [
    {"id": "c", "kind": "cutout", "outline": [[[0, 0], [10, 0], [10, 10]],
                                              [[10, 10], [0, 10], [5, -5], [0, 0]]]}]})");
  EXPECT_EQ(p.line, 2u);
  EXPECT_EQ(p.column, 48u);  // stroke 1's point 0
  EXPECT_NE(p.message.find("crosses itself at (3.33333, 0): the edge from point 0 of stroke 1 meets the edge from "
                           "point 1 of stroke 2 (strokes count from 1, their points from 0)"),
            std::string::npos)
      << p.message;
}

TEST(PartOutline, RefusesAZeroAreaOutline) {
  EXPECT_NE(only(R"({"format": "orchid/1", "components": [
    {"id": "flat", "kind": "cutout", "outline": [[0, 0], [1, 1], [2, 2]]}]})")
                .message.find("no area"),
            std::string::npos);
}

TEST(PartOutline, PreparesACounterClockwiseRingAtTheDetailsSpacing) {
  Problems problems;
  auto doc = test::read(R"({"format": "orchid/1", "components": [
    {"id": "q", "kind": "cutout", "detail": 1, "outline": [[0, 0], [0, 10], [10, 10], [10, 0]]}]})", problems);
  ASSERT_TRUE(doc);
  auto outline = part_outline(*doc, doc->components[0], {}, problems);
  ASSERT_TRUE(outline);
  EXPECT_TRUE(outline->reversed);  // drawn clockwise
  EXPECT_DOUBLE_EQ(outline->spacing, 1);
  EXPECT_EQ(outline->ring.size(), 40u);
  EXPECT_TRUE(problems.empty());
}

TEST(PartOutline, TakesATabletsJitteryCircleWithoutDetailAsTheCircle) {
  // The issue's tablet stroke, doubling back on itself here and there: refused before.
  auto stroke = test::jittery(test::circle(2000, 10), 2000, 0.15, 5);
  for (std::size_t i = 50; i < 2000; i += 250) std::swap(stroke[i], stroke[i + 1]);
  ASSERT_FALSE(ring_is_simple(stroke));
  std::string points;
  for (Vec2 p : stroke) points += (points.empty() ? "[" : ", [") + std::to_string(p.x) + ", " + std::to_string(p.y) + "]";
  Problems problems;
  auto doc = test::read(R"({"format": "orchid/1", "components": [{"id": "o", "kind": "cutout", "outline": [)" + points + "]}]}",
                        problems);
  ASSERT_TRUE(doc);
  auto outline = part_outline(*doc, doc->components[0], {}, problems);
  ASSERT_TRUE(outline) << (problems.empty() ? "" : problems.list()[0].message);
  // The default spacing is the clean circle's perimeter / 96, not the jittery stroke's (about three times longer).
  EXPECT_NEAR(outline->spacing, 2 * M_PI * 10 / 96, 0.02);
  EXPECT_NEAR(double(outline->ring.size()), 96, 4);
}

}  // namespace
}  // namespace orchid

// A component's outline made ready to build on, or refused where it was drawn.
#include "flower/part_outline.h"

#include <gtest/gtest.h>

#include "documents.h"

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

}  // namespace
}  // namespace orchid

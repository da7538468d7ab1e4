// Where a part points from the head, and the line across it.
#include "flower/heading.h"

#include <gtest/gtest.h>

#include "documents.h"

namespace orchid {
namespace {

TEST(SetHeading, PointsAnOutlineFromTheHeadTowardItsMeanWithAcrossOnItsRight) {
  Part part;
  part.mesh.positions = {{2, 0, 5}, {4, 0, 5}, {3, 3, 5}};  // mean (3, 1)
  set_heading(part, Component{}, {3, -3});
  EXPECT_NEAR(part.heading.x, 0, 1e-12);
  EXPECT_NEAR(part.heading.y, 1, 1e-12);
  EXPECT_EQ(part.heading.z, 0);
  EXPECT_NEAR(part.across.x, 1, 1e-12);  // heading x view axis: to the viewer's right of it
  EXPECT_NEAR(part.across.y, 0, 1e-12);
}

TEST(SetHeading, PointsAThreeStrokePartAlongItsAxisStroke) {
  Problems problems;
  auto flower = test::build(R"({"format": "orchid/1", "head": [0, 0], "components": [
    {"id": "s", "kind": "sepal", "axis": [[3, 0], [30, 0]], "left": [[3, 0], [12, 12], [30, 0]],
     "right": [[3, 0], [12, -3], [30, 0]]}]})", problems);
  ASSERT_TRUE(flower) << format_problem(problems.list().at(0));
  const Part& s = flower->parts[0];
  EXPECT_EQ(s.heading, (Vec3{1, 0, 0}));  // though its mean lies well above the axis
  EXPECT_EQ(s.across, (Vec3{0, -1, 0}));
}

TEST(SetHeading, LeavesAPartCentredOnTheHeadPointingNowhere) {
  Part part;
  part.mesh.positions = {{-1, -1, 0}, {1, -1, 0}, {1.0001, 1, 0}, {-1, 1, 0}};
  set_heading(part, Component{}, {0, 0});
  EXPECT_EQ(part.heading, (Vec3{0, 0, 0}));
  EXPECT_EQ(part.across, (Vec3{0, 0, 0}));
}

}  // namespace
}  // namespace orchid

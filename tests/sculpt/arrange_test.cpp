// The sepals and petals an arrange sets round the head.
#include "sculpt/arrange.h"

#include <gtest/gtest.h>

#include <cmath>

#include "documents.h"
#include "mesh_checks.h"
#include "sculpt/pose.h"

namespace orchid {
namespace {

using test::build;
using test::kParts;
using test::part_named;
using test::sorted_positions;
using test::with_ops;

double heading_of(const Part& part) {  // degrees from +y, counter-clockwise
  return std::atan2(-part.heading.x, part.heading.y) * 180 / M_PI;
}

TEST(Arrange, PlacesThreeSepalsAndTwoPetalsAtTheirAnglesRoundTheHead) {
  Problems problems;
  auto f = with_ops(kParts, R"({"arrange": {"sepal": "s", "petal": "p", "sepals": 130, "petals": 75}})", problems);
  ASSERT_TRUE(f) << format_problem(problems.list().at(0));
  ASSERT_EQ(f->parts.size(), 6u);
  EXPECT_NEAR(heading_of(part_named(*f, "s")), 0, 1e-9);
  EXPECT_NEAR(heading_of(part_named(*f, "s-left")), 130, 1e-9);
  EXPECT_NEAR(heading_of(part_named(*f, "s-right")), -130, 1e-9);
  EXPECT_NEAR(heading_of(part_named(*f, "p")), 75, 1e-9);  // drawn on the left, it stays there
  EXPECT_NEAR(heading_of(part_named(*f, "p-mirror")), -75, 1e-9);
  // Where the parts are, not only what they say: the dorsal sepal stands above the head,
  // and each right part is its left one mirrored (less its own plane's offset in z).
  const Part &dorsal = part_named(*f, "s"), &left = part_named(*f, "s-left"), &right = part_named(*f, "s-right");
  const Vec2 up = part_direction(dorsal, f->head);
  EXPECT_NEAR(up.x, 0, 1e-9);
  EXPECT_GT(up.y, 5);
  auto mirrored = sorted_positions(left.mesh, f->head.x), got = sorted_positions(right.mesh);
  ASSERT_EQ(mirrored.size(), got.size());
  const double dz = got[0][2] - mirrored[0][2];
  EXPECT_GT(dz, 0);
  for (std::size_t i = 0; i < got.size(); ++i) {
    EXPECT_NEAR(got[i][0], mirrored[i][0], 1e-9);
    EXPECT_NEAR(got[i][1], mirrored[i][1], 1e-9);
    EXPECT_NEAR(got[i][2] - mirrored[i][2], dz, 1e-12);
  }
  EXPECT_EQ(part_named(*f, "s-left").kind, ComponentKind::Sepal);
  EXPECT_EQ(part_named(*f, "p-mirror").layer, part_named(*f, "p").layer);
}

TEST(Arrange, KeepsAPetalDrawnOnTheRightOnTheRightAndPointsASepalsAxisUp) {
  // An asymmetric three-stroke sepal drawn pointing right, a petal drawn on the right.
  Problems problems;
  auto f = build(R"({"format": "orchid/1", "head": [0, 0], "components": [
    {"id": "s", "kind": "sepal", "axis": [[3, 0], [30, 0]], "left": [[3, 0], [12, 12], [30, 0]],
     "right": [[3, 0], [12, -3], [30, 0]]},
    {"id": "p", "kind": "petal", "outline": [[3, -2], [16, -3], [22, 1], [12, 5], [2, 1]]}],
    "operations": [{"arrange": {"sepal": "s", "petal": "p"}}]})", problems);
  ASSERT_TRUE(f) << format_problem(problems.list().at(0));
  EXPECT_NEAR(heading_of(part_named(*f, "p")), -80, 1e-9);
  EXPECT_NEAR(heading_of(part_named(*f, "p-mirror")), 80, 1e-9);
  // The axis's tip (the middle vertex of a three-stroke layout's ring) is straight above
  // the head, though the sheet's mean is not.
  const Part& s = part_named(*f, "s");
  const Vec3 tip = s.mesh.positions[s.flat.boundary_count / 2];
  EXPECT_NEAR(tip.x, 0, 1e-9);
  EXPECT_NEAR(tip.y, 27, 1e-9);  // snapped: the axis's base on the head
  EXPECT_GT(std::fabs(part_direction(s, f->head).x), 0.5);
}


TEST(Arrange, RefusesAPartCentredOnTheHeadAtTheOperation) {
  Problems problems;
  auto doc = test::read(std::string(kParts) + R"({"arrange": {"sepal": "s", "petal": "p"}}]})", problems);
  ASSERT_TRUE(doc);
  const Operation& op = doc->operations[0];
  Part sepal, petal;
  sepal.id = "s";
  petal.id = "p";
  petal.heading = {-1, 0, 0};
  EXPECT_FALSE(arrange_parts(op, std::get<ArrangeOp>(op.action), sepal, petal, {0, 0}, problems));
  ASSERT_EQ(problems.size(), 1u);
  EXPECT_NE(problems.list()[0].message.find("'s' is centred on the head, so it has no direction to point up"),
            std::string::npos)
      << problems.list()[0].message;
  EXPECT_EQ(problems.list()[0].line, 5u);
}

}  // namespace
}  // namespace orchid

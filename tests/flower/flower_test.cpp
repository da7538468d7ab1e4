// Building a whole flower: every component made into a part, the problems of all of
// them reported, the parts snapped to the head.
#include "flower/flower.h"

#include <gtest/gtest.h>

#include <cmath>

#include "documents.h"

namespace orchid {
namespace {

using test::build;

const char* kTwoParts = R"({"format": "orchid/1", "head": [0, 0], "components": [
  {"id": "back", "kind": "sepal", "outline": [[5, -3], [25, -3], [25, 3], [5, 3]], "detail": 1},
  {"id": "front", "kind": "petal", "snap": false, "outline": [[5, -3], [25, -3], [25, 3], [5, 3]], "detail": 1}]})";

TEST(BuildFlower, SnapsPartsToTheHeadUnlessToldNot) {
  Problems problems;
  auto flower = build(kTwoParts, problems);
  ASSERT_TRUE(flower);
  double back_min_x = INFINITY, front_min_x = INFINITY;
  for (const Vec3& p : flower->parts[0].mesh.positions) back_min_x = std::min(back_min_x, p.x);
  for (const Vec3& p : flower->parts[1].mesh.positions) front_min_x = std::min(front_min_x, p.x);
  EXPECT_NEAR(back_min_x, 0, 1e-12);   // the edge nearest the head now touches it
  EXPECT_NEAR(front_min_x, 5, 1e-12);  // snap: false
}

TEST(BuildFlower, ReportsTheProblemsOfEveryComponentNotOnlyTheFirst) {
  Problems problems;
  EXPECT_FALSE(build(R"({"format": "orchid/1", "components": [
    {"id": "a", "kind": "cutout", "outline": [[0, 0], [1, 1], [2, 2]]},
    {"id": "b", "kind": "cutout", "outline": [[0, 0], [4, 0], [4, 4]]},
    {"id": "c", "kind": "cutout", "outline": [[0, 0], [1, 2], [2, 4]]}]})",
                     problems));
  ASSERT_EQ(problems.size(), 2u);
  EXPECT_EQ(problems.list()[0].component, "a");
  EXPECT_EQ(problems.list()[1].component, "c");
}

TEST(BuildFlower, KeepsTheDocumentsNameUnitsAndHeadAndItsComponentsOrder) {
  Problems problems;
  auto flower = build(R"({"format": "orchid/1", "name": "two", "units": "cm", "head": [1, 2], "components": [
    {"id": "b", "kind": "petal", "outline": [[5, -3], [25, -3], [25, 3], [5, 3]]},
    {"id": "a", "kind": "sepal", "outline": [[5, -3], [25, -3], [25, 3], [5, 3]]}]})",
                      problems);
  ASSERT_TRUE(flower) << format_problem(problems.list().at(0));
  EXPECT_EQ(flower->name, "two");
  EXPECT_EQ(flower->units, Units::Centimetres);
  EXPECT_EQ(flower->head, (Vec2{1, 2}));
  ASSERT_EQ(flower->parts.size(), 2u);
  EXPECT_EQ(flower->parts[0].id, "b");
  EXPECT_EQ(flower->parts[1].id, "a");
}

}  // namespace
}  // namespace orchid

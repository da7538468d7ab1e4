// Planning folds: the area picked, the side that moves, the angle, the order.
#include "sculpt/fold_plan.h"

#include <gtest/gtest.h>

#include "documents.h"

namespace orchid {
namespace {

using test::kLobes;
using test::only;
using test::with_ops;

// The plan of `ops` on the unfolded lobes; the operations live in `doc`.
std::optional<FoldPlan> plan_on_lobes(const std::string& ops, std::optional<Document>& doc, Problems& problems) {
  auto flat = with_ops(kLobes, "", problems);
  doc = test::read(std::string(kLobes) + ops + "]}", problems);
  if (!flat || !doc) return std::nullopt;
  std::vector<ShapingOp> shaping;
  for (std::size_t i = 0; i < doc->operations.size(); ++i) shaping.push_back({i, &doc->operations[i]});
  return plan_folds(shaping, flat->parts[0], 0, problems);
}

TEST(FoldPlan, RefusesAnAtOutsideTheOutline) {
  EXPECT_NE(only(kLobes, R"({"fold": {"component": "t", "at": [50, 0], "angle": 30}})").message.find("outside the outline"),
            std::string::npos);
}

TEST(FoldPlan, RefusesAnAngleThatIsNotAFiniteNumberOrADragAway) {
  Problems problems;
  EXPECT_FALSE(test::read(std::string(kLobes) + R"({"fold": {"component": "t", "at": [15, 0], "angle": "x"}}]})", problems));
  EXPECT_NE(problems.list().at(0).message.find("must be a number"), std::string::npos);
  EXPECT_NE(only(kLobes, R"({"fold": {"component": "t", "at": [20, 0], "drag": [5, 0]}})").message.find("drag toward"),
            std::string::npos);
}

TEST(FoldPlan, ReportsEveryOperationThatCannotBeDone) {
  Problems problems;
  std::optional<Document> doc;
  EXPECT_FALSE(plan_on_lobes(R"({"fold": {"component": "t", "at": [50, 0], "angle": 30}},
    {"fold": {"component": "t", "at": [20, 0], "angle": 30}},
    {"crease": {"component": "t", "line": [[16, -0.5], [16, 0.5]], "side": [20, 0], "angle": 30}})", doc, problems));
  ASSERT_EQ(problems.size(), 2u);
  EXPECT_NE(problems.list()[0].message.find("outside the outline"), std::string::npos);
  EXPECT_NE(problems.list()[1].message.find("does not cut the outline"), std::string::npos);
}

TEST(FoldPlan, PutsChildrenBeforeTheAreasThatHoldThem) {
  Problems problems;
  std::optional<Document> doc;
  const auto plan = plan_on_lobes(R"({"fold": {"component": "t", "at": [9, 0], "angle": 30}},
    {"fold": {"component": "t", "at": [20, 0], "angle": 45}})", doc, problems);
  ASSERT_TRUE(plan) << format_problem(problems.list().at(0));
  ASSERT_EQ(plan->folds.size(), 2u);
  EXPECT_EQ(plan->folds[0].operation, 1u);  // the small lobe, listed second, folds first
  EXPECT_GT(plan->folds[0].depth, plan->folds[1].depth);
  EXPECT_NEAR(plan->folds[0].spec.angle, M_PI / 4, 1e-12);
  EXPECT_TRUE(plan->creases.empty());
}

TEST(FoldPlan, LiftsTheSideOfACreaseAsAHingeAndNumbersItAfterTheAnalysis) {
  Problems problems;
  std::optional<Document> doc;
  const auto plan = plan_on_lobes(
      R"({"crease": {"component": "t", "line": [[16, -9], [16, 9]], "side": [20, 0], "angle": 40}})", doc, problems);
  ASSERT_TRUE(plan) << format_problem(problems.list().at(0));
  ASSERT_EQ(plan->creases.size(), 1u);
  ASSERT_EQ(plan->folds.size(), 1u);
  const PlannedFold& f = plan->folds[0];
  EXPECT_TRUE(f.crease);
  EXPECT_EQ(f.spec.rigidity, 1);
  EXPECT_NEAR(f.spec.normal.x, 1, 1e-12);  // toward the side, x > 16
  Problems none;
  const Part part = with_ops(kLobes, "", none)->parts[0];
  EXPECT_EQ(f.axis, static_cast<int>(part.analysis.axes.size()));
  EXPECT_EQ(f.area, static_cast<int>(part.analysis.areas.size() + plan->creases[0].lifted));
}

TEST(FoldPlan, FindsTheAngleThatShowsADrag) {
  Problems problems;
  std::optional<Document> doc;
  const auto plan = plan_on_lobes(R"({"fold": {"component": "t", "at": [22, 0], "drag": [-3, 0]}})", doc, problems);
  ASSERT_TRUE(plan) << format_problem(problems.list().at(0));
  ASSERT_EQ(plan->folds.size(), 1u);
  EXPECT_GT(plan->folds[0].spec.angle, 0);
  EXPECT_LT(plan->folds[0].spec.angle, M_PI);
}

TEST(FoldPlan, FoldsAnAreaTheRightWayWhenAtLiesOnItsAxis) {
  Problems problems;
  auto on_axis = with_ops(kLobes, R"({"fold": {"component": "t", "at": [14, 0], "angle": 60}})", problems);
  auto inside = with_ops(kLobes, R"({"fold": {"component": "t", "at": [14.2, 0], "angle": 60}})", problems);
  ASSERT_TRUE(on_axis && inside);
  double top_on = -1e9, top_in = -1e9;
  for (const Vec3& p : on_axis->parts[0].mesh.positions) top_on = std::max(top_on, p.z);
  for (const Vec3& p : inside->parts[0].mesh.positions) top_in = std::max(top_in, p.z);
  EXPECT_GT(top_on, 1.0);  // lifted toward the viewer, not folded behind
  EXPECT_NEAR(top_on, top_in, 0.5);
}

}  // namespace
}  // namespace orchid

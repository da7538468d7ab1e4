#include "document/read_operation.h"

#include <gtest/gtest.h>

#include <variant>

#include "json_text.h"

namespace orchid {
namespace {

using test::JsonText;

// The one problem of reading `text` as operations[2], formatted.
std::string only_problem(const std::string& text) {
  JsonText t(text);
  EXPECT_FALSE(read_operation(t.reader, t.root, 2));
  return t.only_problem();
}

TEST(ReadOperations, RefusesMoreOperationsThanTheCommandsBudgetBeforeReadingAny) {
  ReadLimits limits;
  limits.max_operations = 2;
  JsonText t(R"([{"rotate": {"component": "c", "yaw": 1}}, {"bad": 1}, {"bad": 2}])", limits);
  EXPECT_TRUE(read_operations(t.reader, t.root).empty());
  EXPECT_EQ(t.only_problem(), "test.json:1:1: error: there are 3 operations, more than the budget of 2 for one command");
}

TEST(ReadOperation, ReadsAFoldWithItsDefaults) {
  JsonText t(R"({"fold": {"component": "c", "at": [1, 2], "angle": -30}})");
  const auto op = read_operation(t.reader, t.root, 0);
  ASSERT_TRUE(op);
  EXPECT_TRUE(op->shapes());
  EXPECT_EQ(op->component, "c");
  EXPECT_EQ(op->offset, 0u);
  const auto* fold = std::get_if<FoldOp>(&op->action);
  ASSERT_NE(fold, nullptr);
  EXPECT_EQ(fold->at, (Vec2{1, 2}));
  EXPECT_EQ(fold->angle, -30);
  EXPECT_FALSE(fold->drag);
  EXPECT_EQ(fold->arc, 0.5);
  EXPECT_EQ(fold->rigidity, 0);
  EXPECT_EQ(fold->law, FoldLaw::Linear);
}

TEST(ReadOperation, WantsAFoldsAngleOrDragButNotBoth) {
  EXPECT_EQ(only_problem(R"({"fold": {"component": "c", "at": [1, 2]}})"),
            "test.json:1:10: error: component 'c': a fold needs either \"angle\" or \"drag\" (not both)");
  EXPECT_EQ(only_problem(R"({"fold": {"component": "c", "at": [1, 2], "angle": 3, "drag": [1, 0]}})"),
            "test.json:1:10: error: component 'c': a fold needs either \"angle\" or \"drag\" (not both)");
  JsonText t(R"({"fold": {"component": "c", "at": [1, 2], "drag": [1, 0], "law": "isometric", "arc": 0.25}})");
  const auto op = read_operation(t.reader, t.root, 0);
  ASSERT_TRUE(op);
  const FoldOp& fold = std::get<FoldOp>(op->action);
  EXPECT_EQ(fold.drag, (Vec2{1, 0}));
  EXPECT_EQ(fold.law, FoldLaw::Isometric);
  EXPECT_EQ(fold.arc, 0.25);
}

TEST(ReadOperation, ReadsAStraightOrACurvedCrease) {
  JsonText t(R"({"crease": {"component": "c", "line": [[0, -5], [0, 5]], "side": [2, 0], "angle": 40}})");
  const auto op = read_operation(t.reader, t.root, 0);
  ASSERT_TRUE(op);
  const auto* crease = std::get_if<CreaseOp>(&op->action);
  ASSERT_NE(crease, nullptr);
  EXPECT_EQ(crease->line.size(), 2u);
  EXPECT_EQ(crease->side, (Vec2{2, 0}));
  EXPECT_EQ(crease->angle, 40);
  JsonText curved(R"({"crease": {"component": "c", "line": [[0, -5], [1, 0], [0, 5]], "side": [2, 0], "angle": 4}})");
  const auto polyline = read_operation(curved.reader, curved.root, 0);
  ASSERT_TRUE(polyline);
  EXPECT_EQ(std::get<CreaseOp>(polyline->action).line, (std::vector<Vec2>{{0, -5}, {1, 0}, {0, 5}}));
  EXPECT_NE(only_problem(R"({"crease": {"component": "c", "line": [[1, 1], [1, 1], [1, 1]], "side": [2, 0], "angle": 4}})")
                .find("needs 2 distinct points"),
            std::string::npos);
  std::string many = "[0, 0]";
  for (int i = 1; i < 257; ++i) many += ", [" + std::to_string(i) + ", 0]";
  EXPECT_NE(only_problem(R"({"crease": {"component": "c", "line": [)" + many + R"(], "side": [2, 1], "angle": 4}})")
                .find("has at most 256 points (it has 257)"),
            std::string::npos);
  EXPECT_EQ(only_problem(R"({"crease": {"component": "c", "line": [[0, -5], [0, 5]], "side": [2, 0]}})"),
            "test.json:1:12: error: component 'c': a crease needs an \"angle\"");
}

TEST(ReadOperation, RefusesAnUnknownOperationOrOneOfTwoKeys) {
  EXPECT_EQ(
      only_problem(R"({"flod": {}})"),
      "test.json:1:2: error: unknown operation \"flod\" (expected \"fold\", \"crease\", \"rotate\", \"mirror\" or "
      "\"arrange\")");
  EXPECT_NE(only_problem(R"({"fold": {}, "crease": {}})").find("an object with one key"), std::string::npos);
  EXPECT_EQ(only_problem(R"({"mirror": {"as": "q"}})"),
            "test.json:1:12: error: operation 2 needs the \"component\" it applies to");
}

TEST(ReadOperation, ReadsPosesWithTheirDefaults) {
  JsonText t(
      R"([{"rotate": {"component": "c", "yaw": 10}}, {"rotate": {"component": "s", "trackball": {"from": [1, 2], "to": [3, 4]}}},
                 {"mirror": {"component": "p", "as": "q"}}, {"arrange": {"sepal": "s", "petal": "p", "petals": 70}}])");
  const auto ops = read_operations(t.reader, t.root);
  ASSERT_EQ(ops.size(), 4u);
  EXPECT_FALSE(ops[0].shapes());
  const auto* yaw = std::get_if<RotateOp>(&ops[0].action);
  ASSERT_NE(yaw, nullptr);
  EXPECT_EQ(yaw->yaw, 10);
  EXPECT_EQ(yaw->pitch, 0);
  EXPECT_FALSE(yaw->trackball);
  const auto* trackball = std::get_if<RotateOp>(&ops[1].action);
  ASSERT_NE(trackball, nullptr);
  ASSERT_TRUE(trackball->trackball.has_value());
  EXPECT_EQ((*trackball->trackball)[1], (Vec2{3, 4}));
  const auto* mirror = std::get_if<MirrorOp>(&ops[2].action);
  ASSERT_NE(mirror, nullptr);
  EXPECT_EQ(mirror->as, "q");
  EXPECT_EQ(ops[3].component, "s");
  const auto* arrange = std::get_if<ArrangeOp>(&ops[3].action);
  ASSERT_NE(arrange, nullptr);
  EXPECT_EQ(arrange->petal, "p");
  EXPECT_EQ(arrange->sepal_angle, 125);
  EXPECT_EQ(arrange->petal_angle, 70);
}

TEST(ReadOperation, WantsARotateOfYawAndPitchOrATrackballButNotBoth) {
  EXPECT_EQ(
      only_problem(R"({"rotate": {"component": "c"}})"),
      "test.json:1:12: error: component 'c': a rotate needs \"yaw\", \"pitch\" (degrees) or a \"trackball\" drag");
  EXPECT_NE(only_problem(R"({"rotate": {"component": "c", "pitch": 5, "trackball": {"from": [0, 0], "to": [1, 1]}}})")
                .find("not both"),
            std::string::npos);
  EXPECT_NE(
      only_problem(R"({"rotate": {"component": "c", "trackball": {"from": [0, 0]}}})").find("a trackball needs \"to\""),
      std::string::npos);
}

TEST(ReadOperation, KeepsAnArrangesAnglesFromZeroToAHalfTurn) {
  EXPECT_EQ(only_problem(R"({"arrange": {"sepal": "s", "petal": "p", "sepals": 181}})"),
            "test.json:1:52: error: component 's': \"sepals\" must be from 0 to 180 degrees");
}

}  // namespace
}  // namespace orchid

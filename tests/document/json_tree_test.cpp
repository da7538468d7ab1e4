#include "document/json_tree.h"

#include <gtest/gtest.h>

namespace orchid {
namespace {

std::optional<JsonValue> parse(const std::string& text, Problems& problems) {
  return parse_json(SourceFile("t.json", text), problems);
}

TEST(JsonTree, RemembersWhereEveryValueStarts) {
  Problems problems;
  const std::string text = "{\n  \"a\": [1, 2.5e1,\n    true],\n  \"bb\" :\"x\"}";
  auto v = parse(text, problems);
  ASSERT_TRUE(v) << format_problem(problems.list().at(0));
  const JsonValue* a = v->find("a");
  ASSERT_TRUE(a);
  EXPECT_EQ(text.substr(a->offset, 1), "[");
  EXPECT_EQ(text.substr(a->items[0].offset, 1), "1");
  EXPECT_EQ(text.substr(a->items[1].offset, 5), "2.5e1");
  EXPECT_EQ(text.substr(a->items[2].offset, 4), "true");
  EXPECT_EQ(text.substr(v->members[1].key_offset, 4), "\"bb\"");
  EXPECT_EQ(text.substr(v->find("bb")->offset, 3), "\"x\"");
  EXPECT_TRUE(a->items[0].integral);
  EXPECT_FALSE(a->items[1].integral);
  EXPECT_EQ(a->items[1].number, 25);
}

TEST(JsonTree, PlacesSyntaxErrorsAtTheirLineAndColumn) {
  Problems problems;
  EXPECT_FALSE(parse("{\n  \"a\": [1, 2,]\n}", problems));
  ASSERT_EQ(problems.size(), 1u);
  EXPECT_EQ(problems.list()[0].line, 2u);
  EXPECT_EQ(problems.list()[0].column, 14u);  // the stray ]
  EXPECT_NE(problems.list()[0].message.find("invalid JSON"), std::string::npos);
}

TEST(JsonTree, RefusesNumbersThatAreNotFinite) {
  Problems problems;
  EXPECT_FALSE(parse("[0, 1e999]", problems));
  ASSERT_EQ(problems.size(), 1u);
  EXPECT_EQ(problems.list()[0].column, 5u);
  EXPECT_NE(problems.list()[0].message.find("finite"), std::string::npos);
}

TEST(JsonTree, RefusesDuplicateKeys) {
  Problems problems;
  EXPECT_FALSE(parse("{\"a\": 1, \"a\": 2}", problems));
  ASSERT_EQ(problems.size(), 1u);
  EXPECT_EQ(problems.list()[0].column, 10u);
  EXPECT_NE(problems.list()[0].message.find("duplicate key"), std::string::npos);
}

TEST(JsonTree, RefusesDeepNestingInsteadOfOverflowingTheStack) {
  Problems problems;
  EXPECT_FALSE(parse(std::string(100000, '['), problems));
  ASSERT_EQ(problems.size(), 1u);
  EXPECT_NE(problems.list()[0].message.find("levels deep"), std::string::npos);
}

TEST(JsonTree, CountsColumnsInCharactersNotBytes) {
  Problems problems;
  EXPECT_FALSE(parse("{\"é\": x}", problems));
  ASSERT_EQ(problems.size(), 1u);
  EXPECT_EQ(problems.list()[0].column, 7u);
}

TEST(JsonTree, DoesNotCountAByteOrderMarkAsAColumn) {
  Problems problems;
  EXPECT_FALSE(parse("\xEF\xBB\xBF{\"a\": x}", problems));
  ASSERT_EQ(problems.size(), 1u);
  EXPECT_EQ(problems.list()[0].column, 7u);
}

TEST(JsonTree, RefusesMoreValuesThanItsLimit) {
  Problems problems;
  JsonLimits limits;
  limits.max_values = 10;
  EXPECT_FALSE(parse_json(SourceFile("t.json", "[1, 2, 3, 4, 5, 6, 7, 8, 9, 10, 11]"), problems, limits));
  ASSERT_EQ(problems.size(), 1u);
  EXPECT_NE(problems.list()[0].message.find("more than 10 values"), std::string::npos);
}

TEST(JsonTree, FindsADuplicateAmongManyKeys) {
  std::string text = "{";
  for (int i = 0; i < 20000; ++i) text += "\"k" + std::to_string(i) + "\": 0, ";
  text += "\"k123\": 1}";
  Problems problems;
  EXPECT_FALSE(parse(text, problems));
  ASSERT_EQ(problems.size(), 1u);
  EXPECT_NE(problems.list()[0].message.find("duplicate key \"k123\""), std::string::npos);
}

TEST(JsonTree, KeepsEachObjectsKeysToItselfAndItsChildrenInOrder) {
  Problems problems;
  const std::string text = R"({"a": {"a": [1, {"a": 2}], "b": []}, "b": [[3], {}], "c": "x"})";
  auto v = parse(text, problems);
  ASSERT_TRUE(v) << format_problem(problems.list().at(0));
  ASSERT_EQ(v->members.size(), 3u);
  const JsonValue& inner = v->members[0].value;
  ASSERT_EQ(inner.members.size(), 2u);
  EXPECT_EQ(inner.members[0].value.items[1].find("a")->number, 2);
  EXPECT_TRUE(inner.members[1].value.items.empty());
  EXPECT_EQ(v->find("b")->items[0].items[0].number, 3);
  EXPECT_EQ(v->find("c")->string, "x");
  Problems again;  // a key of the outer object repeated after a child object used it
  EXPECT_FALSE(parse(R"({"a": {"b": 1}, "b": 2, "b": 3})", again));
  ASSERT_EQ(again.size(), 1u);
  EXPECT_NE(again.list()[0].message.find("duplicate key \"b\" (first at line 1, column 17)"), std::string::npos)
      << again.list()[0].message;
}

TEST(Problems, KeepsTheFirstHundredAndCountsTheRest) {
  Problems problems;
  const SourceFile source("t.json", "x");
  for (int i = 0; i < 150; ++i) problems.at(source, 0, "", "bad");
  EXPECT_EQ(problems.size(), 150u);
  EXPECT_EQ(problems.list().size(), Problems::kMaxKept);
  EXPECT_EQ(problems.dropped(), 50u);
}

TEST(JsonTree, RefusesTrailingGarbageAndEmptyInput) {
  Problems p1, p2;
  EXPECT_FALSE(parse("{} x", p1));
  EXPECT_FALSE(parse("", p2));
}

}  // namespace
}  // namespace orchid

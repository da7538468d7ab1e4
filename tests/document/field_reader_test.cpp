#include "document/field_reader.h"

#include <gtest/gtest.h>

#include <cmath>

#include "json_text.h"

namespace orchid {
namespace {

using test::JsonText;

TEST(ClosestKey, SuggestsAKnownKeyWithinTwoEdits) {
  EXPECT_EQ(closest_key("sanp", {"layer", "snap", "material"}), "snap");
  EXPECT_EQ(closest_key("colour", {"color"}), "color");
}

TEST(ClosestKey, SuggestsNothingThreeEditsAway) {
  EXPECT_FALSE(closest_key("xyz", {"snap", "layer"}));
  EXPECT_FALSE(closest_key("outlines!!", {"outline"}));
}

TEST(ClosestKey, PrefersTheNearestAndThenTheFirst) {
  EXPECT_EQ(closest_key("abcd", {"abxy", "abce"}), "abce");
  EXPECT_EQ(closest_key("ab", {"abc", "abd"}), "abc");
}

TEST(ObjectKeys, ReportsEachKeyNotTakenInFileOrderWithASuggestionOrTheList) {
  JsonText t(R"({"a": 1, "snp": 2,
    "zzzz": 3})");
  ObjectKeys keys(t.reader, t.root, "a thing", {"a", "snap"});
  ASSERT_NE(keys.take("a"), nullptr);
  EXPECT_EQ(keys.take("snap"), nullptr);
  keys.finish();
  ASSERT_EQ(t.problems.size(), 2u);
  EXPECT_EQ(format_problem(t.problems.list()[0]),
            "test.json:1:10: error: unknown key \"snp\" in a thing (did you mean \"snap\"?)");
  EXPECT_EQ(format_problem(t.problems.list()[1]),
            "test.json:2:5: error: unknown key \"zzzz\" in a thing (expected one of \"a\", \"snap\")");
}

TEST(FieldReader, SaysWhichTypeItWantedAndWhichItFound) {
  JsonText t(R"({"x": "1"})");
  EXPECT_FALSE(t.reader.number(t.root.members[0].value, "\"x\""));
  EXPECT_EQ(t.only_problem(), "test.json:1:7: error: \"x\" must be a number, not a string");
}

TEST(FieldReader, RefusesANumberThatIsNotFinite) {
  JsonText t(R"({"x": 0})");
  JsonValue x = t.root.members[0].value;
  x.number = INFINITY;  // parse_json refuses 1e999 itself; a reader must not rely on it
  EXPECT_FALSE(t.reader.number(x, "\"x\""));
  EXPECT_EQ(t.only_problem(), "test.json:1:7: error: \"x\" is out of range (not a finite number)");
}

TEST(FieldReader, PlacesProblemsInTheComponentBeingRead) {
  JsonText t(R"([true])");
  t.reader.set_component("lip");
  EXPECT_FALSE(t.reader.point(t.root.items[0], "\"head\""));
  EXPECT_EQ(t.only_problem(), "test.json:1:2: error: component 'lip': \"head\" must be an array, not a boolean");
}

TEST(FieldReader, RefusesAPointThatIsNotTwoNumbers) {
  JsonText t(R"([[1, 2, 3], [1, "y"]])");
  EXPECT_FALSE(t.reader.point(t.root.items[0], "\"at\""));
  EXPECT_EQ(t.only_problem(), "test.json:1:2: error: \"at\" must be a point [x, y], not 3 numbers");
  JsonText y(R"([[1, "y"]])");
  EXPECT_FALSE(y.reader.point(y.root.items[0], "\"at\""));
  EXPECT_EQ(y.only_problem(), "test.json:1:6: error: \"at\" y must be a number, not a string");
}

TEST(FieldReader, KeepsCoordinatesWithinAKilometreInTheDocumentsUnits) {
  JsonText t(R"([1000, 1001, 1e6, 1000001])");
  EXPECT_EQ(t.reader.coordinate(t.root.items[2], "x"), 1e6);  // millimetres until told
  EXPECT_FALSE(t.reader.coordinate(t.root.items[3], "x"));
  t.reader.set_units(Units::Metres);
  EXPECT_EQ(t.reader.coordinate(t.root.items[0], "x"), 1000);
  EXPECT_FALSE(t.reader.coordinate(t.root.items[1], "x"));
  ASSERT_EQ(t.problems.size(), 2u);
  EXPECT_EQ(t.problems.list()[0].message, "x is 1e+06, too far from the origin (at most 1e+06 mm)");
  EXPECT_EQ(t.problems.list()[1].message, "x is 1001, too far from the origin (at most 1000 m)");
}

TEST(FieldReader, ReadsAStrokeWithThePlaceOfEachPoint) {
  JsonText t(R"([[0, 0], [3, 4]])");
  const auto s = t.reader.stroke(t.root, "outline");
  ASSERT_TRUE(s);
  EXPECT_EQ(s->points, (std::vector<Vec2>{{0, 0}, {3, 4}}));
  EXPECT_EQ(s->point_offsets, (std::vector<std::size_t>{1, 9}));
  EXPECT_EQ(s->offset, 0u);
}

TEST(FieldReader, RefusesAStrokeOverThePointLimitAndNamesEachBadPoint) {
  ReadLimits limits;
  limits.max_stroke_points = 2;
  JsonText t(R"([[0, 0], [1, 0], [0, 1]])", limits);
  EXPECT_FALSE(t.reader.stroke(t.root, "outline"));
  EXPECT_EQ(t.only_problem(), "test.json:1:1: error: \"outline\" has 3 points, more than the limit of 2");
  JsonText bad(R"([[0, 0], 7, [0, 1], {}])");
  EXPECT_FALSE(bad.reader.stroke(bad.root, "axis"));
  ASSERT_EQ(bad.problems.size(), 2u);
  EXPECT_EQ(bad.problems.list()[0].message, "point 1 of \"axis\" must be an array, not a number");
  EXPECT_EQ(bad.problems.list()[1].message, "point 3 of \"axis\" must be an array, not an object");
}

TEST(FieldReader, ReadsAColourAsLinearRgbAndRefusesOtherStrings) {
  JsonText t(R"(["#ffffff", "white"])");
  const auto white = t.reader.color(t.root.items[0]);
  ASSERT_TRUE(white);
  EXPECT_EQ(white->g, 1);
  EXPECT_FALSE(t.reader.color(t.root.items[1]));
  EXPECT_EQ(t.only_problem(), "test.json:1:13: error: \"color\" must be \"#rrggbb\" or \"#rgb\", not \"white\"");
}

TEST(FieldReader, TakesAComponentIdOfLettersDigitsUnderscoresAndHyphens) {
  JsonText t(R"(["dorsal_sepal-2", "m m"])");
  EXPECT_EQ(t.reader.component_id(t.root.items[0], "\"as\""), "dorsal_sepal-2");
  EXPECT_FALSE(t.reader.component_id(t.root.items[1], "\"as\""));
  EXPECT_EQ(t.only_problem(), "test.json:1:20: error: \"as\" must be 1 to 64 letters, digits, '_' or '-', not \"m m\"");
}

}  // namespace
}  // namespace orchid

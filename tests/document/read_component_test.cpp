#include "document/read_component.h"

#include <gtest/gtest.h>

#include "json_text.h"

namespace orchid {
namespace {

using test::JsonText;

std::optional<Component> read(JsonText& t) { return read_component(t.reader, t.root, 3); }

// The one problem of reading `text` as components[3], formatted.
std::string only_problem(const std::string& text) {
  JsonText t(text);
  EXPECT_FALSE(read(t));
  return t.only_problem();
}

TEST(ReadComponent, ReadsEveryCommonFieldAndDefaultsTheRest) {
  JsonText t(R"({"id": "a", "kind": "petal", "outline": [[0, 0], [3, 0], [3, 2]], "detail": 0.5,
      "layer": 4, "snap": false, "material": {"color": "#ff8000"}})");
  const auto a = read(t);
  ASSERT_TRUE(a);
  EXPECT_EQ(a->kind, ComponentKind::Petal);
  EXPECT_EQ(a->surface, SurfaceKind::Cutout);
  EXPECT_EQ(a->detail, 0.5);
  EXPECT_EQ(a->layer, 4);
  EXPECT_FALSE(a->snap);
  EXPECT_TRUE(a->material.color_given);
  JsonText plain(R"({"id": "b", "kind": "labellum", "outline": [[0, 0], [1, 0], [0, 1]]})");
  const auto b = read(plain);
  ASSERT_TRUE(b);
  EXPECT_EQ(b->layer, default_layer(ComponentKind::Labellum));
  EXPECT_TRUE(b->snap);
  EXPECT_FALSE(b->detail);
  EXPECT_FALSE(b->material.color_given);
}

TEST(ReadComponent, NamesItsProblemsByIndexUntilItHasAnId) {
  EXPECT_EQ(only_problem(R"({"kind": "cutout", "outline": [[0, 0], [1, 0], [0, 1]]})"),
            "test.json:1:1: error: component 'components[3]': a component needs an \"id\"");
  EXPECT_EQ(only_problem(R"({"id": "m", "kind": "leaf", "outline": [[0, 0], [1, 0], [0, 1]]})"),
            "test.json:1:21: error: component 'm': unknown kind \"leaf\" (expected \"sepal\", \"petal\", \"labellum\", "
            "\"column\" or \"cutout\")");
}

TEST(ReadComponent, ReadsALabellumProfileWithItsRipple) {
  JsonText t(R"({"id": "lip", "kind": "labellum",
    "ripple": {"height": 1.2, "count": 10}, "profile": [[-8, -3], [-3, -19], [0, -20], [3, -19], [8, -3]]})");
  const auto c = read(t);
  ASSERT_TRUE(c);
  EXPECT_EQ(c->surface, SurfaceKind::Profile);
  EXPECT_EQ(c->ripple_height, 1.2);
  EXPECT_EQ(c->ripple_count, 10);
  EXPECT_NE(
      only_problem(R"({"id": "p", "kind": "petal", "profile": [[-8, -3], [0, -20], [8, -3]]})").find("labellum only"),
      std::string::npos);
}

TEST(ReadComponent, RefusesARippleWithoutAProfileAndACountThatIsNotWhole) {
  EXPECT_NE(
      only_problem(R"({"id": "c", "kind": "cutout", "outline": [[0, 0], [1, 0], [0, 1]], "ripple": {"count": 2}})")
          .find("a \"ripple\" goes with a labellum's \"profile\""),
      std::string::npos);
  EXPECT_NE(
      only_problem(
          R"({"id": "l", "kind": "labellum", "profile": [[-8, -3], [0, -20], [8, -3]], "ripple": {"count": 2.5}})")
          .find("a whole number from 0 to 64"),
      std::string::npos);
}

TEST(ReadComponent, ReadsAProfileLabellumsDepthFromZeroToOne) {
  JsonText t(R"({"id": "lip", "kind": "labellum", "depth": 0.25, "profile": [[-8, -3], [0, -20], [8, -3]]})");
  const auto c = read(t);
  ASSERT_TRUE(c);
  EXPECT_EQ(c->depth, 0.25);
  JsonText pouch(R"({"id": "lip", "kind": "labellum", "profile": [[-8, -3], [0, -20], [8, -3]]})");
  EXPECT_EQ(read(pouch)->depth, 1);  // the paper's pouch by default
  for (const char* bad : {"-0.01", "1.5"})
    EXPECT_NE(
        only_problem(
            std::string(R"({"id": "l", "kind": "labellum", "profile": [[-8, -3], [0, -20], [8, -3]], "depth": )") +
            bad + "}")
            .find("a labellum's \"depth\" is a number from 0 (a flat lip) to 1"),
        std::string::npos)
        << bad;
  EXPECT_NE(only_problem(R"({"id": "c", "kind": "cutout", "outline": [[0, 0], [1, 0], [0, 1]], "depth": 0})")
                .find("a \"depth\" goes with a labellum's \"profile\""),
            std::string::npos);
}

TEST(ReadComponent, ReadsAThreeStrokeSepalWithItsModifiers) {
  JsonText t(R"({"id": "s", "kind": "sepal",
    "axis": [[0, 4], [0, 40]], "left": [[0, 4], [-9, 20], [0, 40]], "right": [[0, 4], [9, 20], [0, 40]],
    "modifiers": [{"across": 0.5, "curve": [[-1, 2], [0, 0], [1, 2]]}, {"along": [[0, 0], [0.7, 3], [1, 1]]}]})");
  const auto c = read(t);
  ASSERT_TRUE(c);
  EXPECT_EQ(c->surface, SurfaceKind::ThreeStroke);
  EXPECT_EQ(c->left.points.size(), 3u);
  ASSERT_EQ(c->modifiers.size(), 2u);
  EXPECT_EQ(c->modifiers[0].kind, Modifier::Kind::Across);
  EXPECT_EQ(c->modifiers[0].at, 0.5);
  EXPECT_EQ(c->modifiers[1].kind, Modifier::Kind::Along);
  EXPECT_EQ(c->modifiers[1].curve.size(), 3u);
}

TEST(ReadComponent, RefusesHalfAThreeStrokePartOrOneMixedWithAnOutline) {
  EXPECT_NE(only_problem(R"({"id": "s", "kind": "sepal",
    "axis": [[0, 4], [0, 40]], "left": [[0, 4], [-9, 20], [0, 40]]})")
                .find("needs \"right\""),
            std::string::npos);
  EXPECT_NE(only_problem(R"({"id": "s", "kind": "cutout",
    "axis": [[0, 4], [0, 40]], "left": [[0, 4], [-9, 20], [0, 40]], "right": [[0, 4], [9, 20], [0, 40]]})")
                .find("make sepals and petals"),
            std::string::npos);
  EXPECT_NE(only_problem(R"({"id": "s", "kind": "sepal", "outline": [[0, 0], [1, 0], [0, 1]],
    "axis": [[0, 4], [0, 40]], "left": [[0, 4], [-9, 20], [0, 40]], "right": [[0, 4], [9, 20], [0, 40]]})")
                .find("one of them"),
            std::string::npos);
}

TEST(ReadComponent, RefusesAProfileWithThreeStrokesAndModifiersOnAnOutline) {
  JsonText both(R"({"id": "s", "kind": "sepal", "profile": [[-8, -3], [0, -20], [8, -3]],
    "axis": [[0, 4], [0, 40]], "left": [[0, 4], [-9, 20], [0, 40]], "right": [[0, 4], [9, 20], [0, 40]]})");
  EXPECT_FALSE(read(both));
  ASSERT_EQ(both.problems.size(), 2u);  // a sepal's profile, then the two surfaces
  EXPECT_EQ(format_problem(both.problems.list()[1]),
            "test.json:1:41: error: component 's': a part is a \"profile\" or three strokes, not both");
  EXPECT_NE(only_problem(R"({"id": "c", "kind": "cutout", "outline": [[0, 0], [1, 0], [0, 1]],
    "modifiers": [{"along": [[0, 0], [1, 1]]}]})")
                .find("warp three-stroke parts only"),
            std::string::npos);
}

TEST(ReadComponent, RefusesAModifierThatIsNeitherAcrossNorAlong) {
  EXPECT_NE(only_problem(R"({"id": "s", "kind": "sepal",
    "axis": [[0, 4], [0, 40]], "left": [[0, 4], [-9, 20], [0, 40]], "right": [[0, 4], [9, 20], [0, 40]],
    "modifiers": [{"across": 0.5, "along": [[0, 0], [1, 1]]}]})")
                .find("a modifier is either"),
            std::string::npos);
}

TEST(ReadComponent, SaysWhichMaterialFeaturesAreNotSupportedYet) {
  EXPECT_NE(only_problem(R"({"id": "c", "kind": "column", "outline": [[0,0],[1,0],[0,1]], "material": {"bump": {}}})")
                .find("a material \"bump\" is not supported by this version of orchidc yet"),
            std::string::npos);
}

// A sepal with the one modifier `modifier`.
std::string sepal_with(const std::string& modifier) {
  return R"({"id": "s", "kind": "sepal", "axis": [[0, 4], [0, 40]], "left": [[0, 4], [-9, 20], [0, 40]],
    "right": [[0, 4], [9, 20], [0, 40]], "modifiers": [)" +
         modifier + "]}";
}

TEST(ReadComponent, RefusesAnAcrossCurveOutsideTheEdgesAtItsPoint) {
  JsonText edges(sepal_with(R"({"across": 0.5, "curve": [[-1, 2], [0, 0], [1, 2]]})"));
  EXPECT_TRUE(read(edges));
  EXPECT_EQ(only_problem(sepal_with(R"({"across": 0.5, "curve": [[-1, 2], [0, 0], [1.5, 2]]})")),
            "test.json:2:99: error: component 's': point 2 of \"curve\" has x 1.5, outside -1 to 1");
  EXPECT_NE(only_problem(sepal_with(R"({"across": 0.5, "curve": [[-1.01, 2], [1, 2]]})")).find("x -1.01, outside"),
            std::string::npos);
}

TEST(ReadComponent, RefusesAnAlongCurveOutsideBaseAndTipAtItsPoint) {
  JsonText ends(sepal_with(R"({"along": [[0, 0], [0.7, 3], [1, 1]]})"));
  EXPECT_TRUE(read(ends));
  EXPECT_EQ(only_problem(sepal_with(R"({"along": [[-0.5, 0], [1, 1]]})")),
            "test.json:2:67: error: component 's': point 0 of \"along\" has t -0.5, outside 0 to 1");
  EXPECT_NE(only_problem(sepal_with(R"({"along": [[0, 0], [1.01, 1]]})")).find("t 1.01, outside 0 to 1"),
            std::string::npos);
}

TEST(ReadComponent, QuotesAndCutsAnEchoedKindOrColour) {
  const std::string kind = only_problem(R"({"id": "a", "kind": "\u001b[2J\u0007)" + std::string(5000, 'k') +
                                        R"(", "outline": [[0, 0], [1, 0], [0, 1]]})");
  EXPECT_NE(kind.find("unknown kind \"\\x1b[2J\\x07kkk"), std::string::npos) << kind;
  EXPECT_NE(kind.find("\"... (5005 bytes)"), std::string::npos) << kind;
  EXPECT_LT(kind.size(), 400u);
  const std::string colour = only_problem(
      R"({"id": "a", "kind": "cutout", "outline": [[0, 0], [1, 0], [0, 1]], "material": {"color": "#\u009b31m"}})");
  EXPECT_NE(colour.find("not \"#\\u009b31m\""), std::string::npos) << colour;
}

TEST(ReadComponent, JoinsAnOutlineDrawnInSeveralStrokes) {
  JsonText t(R"({"id": "c", "kind": "cutout", "outline": [[[4, 4], [0, 4], [0, 0]], [[0, 0], [4, 0], [4, 4]]]})");
  const auto c = read(t);
  ASSERT_TRUE(c) << t.only_problem();
  EXPECT_EQ(c->surface, SurfaceKind::Cutout);
  EXPECT_EQ(c->outline.points, (std::vector<Vec2>{{4, 4}, {0, 4}, {0, 0}, {4, 0}}));
  EXPECT_EQ(c->outline.point_offsets.size(), 4u);
  EXPECT_EQ(c->outline.offset, 41u);  // the outline's array
}

TEST(ReadComponent, CutsStrokesThatOvershootAtTheirJoints) {
  // The reviewer's lens: two arcs, each end 0.3 past the other (tolerance 0.82); joined
  // end to end they crossed themselves near both joints.
  JsonText t(R"({"id": "c", "kind": "cutout", "outline": [[[-20.2, -0.3], [-10, 7], [0, 10], [10, 7], [20.2, -0.3]],
                                                          [[20.2, 0.3], [10, -7], [0, -10], [-10, -7], [-20.2, 0.3]]]})");
  const auto c = read(t);
  ASSERT_TRUE(c) << t.only_problem();
  ASSERT_EQ(c->outline.points.size(), 8u);  // each stroke's end point cut off at its crossing
  EXPECT_GT(c->outline.points[0].x, -20.2);
  EXPECT_NEAR(c->outline.points[0].y, 0.0, 0.05);
  EXPECT_NEAR(c->outline.points[4].y, 0.0, 0.05);
  EXPECT_EQ(c->outline.points[1], (Vec2{-10, 7}));
}

TEST(ReadComponent, PlacesAnOutlineThatDoesNotJoinAtTheOffendingStroke) {
  EXPECT_EQ(
      only_problem(R"({"id": "c", "kind": "cutout", "outline": [[[4, 4], [0, 4], [0, 0]], [[0, 0], [4, 0], [4, 3]]]})"),
      "test.json:1:44: error: component 'c': the first point of stroke 1 of the outline is 1 from every "
      "other stroke end (gaps up to 0.113 are closed): the outline is open there");
  EXPECT_EQ(only_problem(R"({"id": "c", "kind": "cutout", "outline": [[[0, 0], [4, 0], [0, 4]], [[1, 1]]]})"),
            "test.json:1:69: error: component 'c': stroke 2 of the outline has 1 point; a stroke that joins "
            "others needs at least 2");
}

TEST(ReadComponent, RefusesAnOutlineMixingPointsAndStrokesAtTheOddItem) {
  EXPECT_EQ(only_problem(R"({"id": "c", "kind": "cutout", "outline": [[[0, 0], [4, 0], [0, 4]], [1, 1]]})"),
            "test.json:1:69: error: component 'c': item 1 of \"outline\" is a point, but item 0 is a stroke: an "
            "outline is one stroke [[x, y], ...] or a list of strokes [[[x, y], ...], ...]");
  EXPECT_NE(only_problem(R"({"id": "c", "kind": "cutout", "outline": [[0, 0], [4, 0], [[0, 4], [0, 0]]]})")
                .find("1:59: error: component 'c': item 2 of \"outline\" is a stroke, but item 0 is a point"),
            std::string::npos);
  EXPECT_NE(
      only_problem(R"({"id": "c", "kind": "cutout", "outline": [[[0, 0], [4, 0]], [[4, 0], [1]]]})").find("1:70:"),
      std::string::npos);
}

}  // namespace
}  // namespace orchid

#include "document/read_document.h"

#include <gtest/gtest.h>

#include <cmath>
#include <variant>

namespace orchid {
namespace {

const char* kGood = R"({
  "format": "orchid/1",
  "name": "test",
  "units": "cm",
  "head": [1, 2],
  "components": [
    { "id": "a", "kind": "petal", "outline": [[0, 0], [3, 0], [3, 2]], "detail": 0.5,
      "layer": 4, "snap": false, "material": { "color": "#ff8000" } },
    { "id": "b", "kind": "cutout", "outline": [[0, 0], [1, 0], [0, 1]] }
  ]
})";

std::optional<Document> read(const std::string& text, Problems& problems) {
  return read_document(SourceFile("doc.json", text), problems);
}

// The one problem of reading `text`, with its place.
Problem only_problem(const std::string& text) {
  Problems problems;
  EXPECT_FALSE(read(text, problems).has_value());
  EXPECT_EQ(problems.size(), 1u);
  for (const Problem& p : problems.list()) std::cerr << format_problem(p) << "\n";
  return problems.empty() ? Problem{} : problems.list()[0];
}

TEST(ReadDocument, ReadsEveryCutoutField) {
  Problems problems;
  auto doc = read(kGood, problems);
  ASSERT_TRUE(doc);
  EXPECT_EQ(doc->name, "test");
  EXPECT_EQ(doc->units, Units::Centimetres);
  EXPECT_EQ(doc->head, (Vec2{1, 2}));
  ASSERT_EQ(doc->components.size(), 2u);
  const Component& a = doc->components[0];
  EXPECT_EQ(a.id, "a");
  EXPECT_EQ(a.kind, ComponentKind::Petal);
  EXPECT_EQ(a.outline.points.size(), 3u);
  EXPECT_EQ(*a.detail, 0.5);
  EXPECT_EQ(a.layer, 4);
  EXPECT_FALSE(a.snap);
  EXPECT_NEAR(a.material.color.r, 1.0, 1e-12);
  EXPECT_NEAR(a.material.color.g, 0.2158605, 1e-6);  // sRGB 0x80 in linear light
  EXPECT_NEAR(a.material.color.b, 0.0, 1e-12);
  const Component& b = doc->components[1];
  EXPECT_EQ(b.layer, default_layer(ComponentKind::Cutout));
  EXPECT_TRUE(b.snap);
  EXPECT_FALSE(b.detail.has_value());
}

TEST(ReadDocument, DefaultsTheNameToTheFileStemAndUnitsToMillimetres) {
  Problems problems;
  auto doc = read_document(SourceFile("dir/mitten.json",
                                      R"({"format": "orchid/1", "components": [{"id": "m", "kind": "cutout",
                                          "outline": [[0,0],[1,0],[0,1]]}]})"),
                           problems);
  ASSERT_TRUE(doc);
  EXPECT_EQ(doc->name, "mitten");
  EXPECT_EQ(doc->units, Units::Millimetres);
  EXPECT_DOUBLE_EQ(metres_per_unit(Units::Pixels), 0.0254 / 96);
}

TEST(ReadDocument, RefusesAnUnknownKeyAtItsPlaceAndSuggestsTheNearOne) {
  const Problem p = only_problem(R"({"format": "orchid/1", "components": [
    {"id": "m", "kind": "cutout", "outline": [[0,0],[1,0],[0,1]], "sanp": false}]})");
  EXPECT_EQ(p.line, 2u);
  EXPECT_EQ(p.column, 67u);
  EXPECT_EQ(p.component, "m");
  EXPECT_NE(p.message.find("did you mean \"snap\""), std::string::npos) << p.message;
}

TEST(ReadDocument, NamesTheComponentAndPointOfAWrongNumber) {
  const Problem p = only_problem(R"({"format": "orchid/1", "components": [
    {"id": "m", "kind": "cutout", "outline": [[0,0],[1,"x"],[0,1]]}]})");
  EXPECT_EQ(p.line, 2u);
  EXPECT_EQ(p.column, 56u);  // the "x"
  EXPECT_EQ(p.component, "m");
  EXPECT_NE(p.message.find("point 1"), std::string::npos) << p.message;
}

TEST(ReadDocument, RefusesUnknownKindsBadIdsAndDuplicateIds) {
  EXPECT_NE(only_problem(R"({"format": "orchid/1", "components": [{"id": "m", "kind": "leaf", "outline": [[0,0],[1,0],[0,1]]}]})")
                .message.find("unknown kind"),
            std::string::npos);
  EXPECT_NE(only_problem(R"({"format": "orchid/1", "components": [{"id": "m m", "kind": "cutout", "outline": [[0,0],[1,0],[0,1]]}]})")
                .message.find("\"id\" must be"),
            std::string::npos);
  const Problem dup = only_problem(R"({"format": "orchid/1", "components": [
      {"id": "m", "kind": "cutout", "outline": [[0,0],[1,0],[0,1]]},
      {"id": "m", "kind": "cutout", "outline": [[0,0],[1,0],[0,1]]}]})");
  EXPECT_EQ(dup.line, 3u);
  EXPECT_NE(dup.message.find("duplicate id"), std::string::npos);
}

TEST(ReadDocument, RefusesAWrongFormatUnitsAndLayer) {
  EXPECT_NE(only_problem(R"({"format": "orchid/2", "components": [{"id": "m", "kind": "cutout", "outline": [[0,0],[1,0],[0,1]]}]})")
                .message.find("unsupported format"),
            std::string::npos);
  EXPECT_NE(only_problem(R"({"format": "orchid/1", "units": "in", "components": [{"id": "m", "kind": "cutout", "outline": [[0,0],[1,0],[0,1]]}]})")
                .message.find("unknown units"),
            std::string::npos);
  EXPECT_NE(only_problem(R"({"format": "orchid/1", "components": [{"id": "m", "kind": "cutout", "layer": 1.5, "outline": [[0,0],[1,0],[0,1]]}]})")
                .message.find("whole number"),
            std::string::npos);
  EXPECT_NE(only_problem(R"({"format": "orchid/1", "components": [{"id": "m", "kind": "cutout", "detail": -1, "outline": [[0,0],[1,0],[0,1]]}]})")
                .message.find("positive"),
            std::string::npos);
}

TEST(ReadDocument, AcceptsAWholeNumberWrittenWithAFraction) {
  Problems problems;
  auto doc = read(R"({"format": "orchid/1", "components": [{"id": "m", "kind": "cutout", "layer": 2.0,
                      "outline": [[0,0],[1,0],[0,1]]}]})", problems);
  ASSERT_TRUE(doc);
  EXPECT_EQ(doc->components[0].layer, 2);
}

TEST(ReadDocument, RefusesACoordinateFartherThanAKilometreInItsUnits) {
  const Problem p = only_problem(R"({"format": "orchid/1", "units": "cm", "components": [
      {"id": "far", "kind": "cutout", "outline": [[0,0],[1e6,0],[0,1]]}]})");
  EXPECT_EQ(p.component, "far");
  EXPECT_EQ(p.line, 2u);
  EXPECT_NE(p.message.find("at most 100000 cm"), std::string::npos) << p.message;
}

TEST(ReadDocument, ReportsEveryProblemNotJustTheFirst) {
  Problems problems;
  EXPECT_FALSE(read(R"({"format": "orchid/1", "colour": 1, "components": [
      {"id": "a", "kind": "cutout"}, {"kind": "cutout", "outline": [[0,0],[1,0],[0,1]]}]})",
                    problems));
  EXPECT_EQ(problems.size(), 3u);  // unknown key, missing outline, missing id
}

TEST(ReadDocument, SaysWhatIsNotSupportedYet) {
  const Problem p = only_problem(R"({"format": "orchid/1", "components": [
      {"id": "c", "kind": "column", "outline": [[0,0],[1,0],[0,1]], "material": {"bump": {"from": "texture"}}}]})");
  EXPECT_NE(p.message.find("not supported"), std::string::npos);
}

TEST(ReadDocument, ReadsPosesWithTheirDefaults) {
  Problems problems;
  auto doc = read(R"({"format": "orchid/1", "components": [
      {"id": "c", "kind": "column", "outline": [[0,0],[1,0],[0,1]]},
      {"id": "s", "kind": "sepal", "outline": [[0,0],[1,0],[0,1]]}, {"id": "p", "kind": "petal", "outline": [[0,0],[1,0],[0,1]]}],
    "operations": [{"rotate": {"component": "c", "yaw": 10}}, {"rotate": {"component": "s", "trackball": {"from": [1, 2], "to": [3, 4]}}},
                   {"mirror": {"component": "p", "as": "q"}}, {"arrange": {"sepal": "s", "petal": "p", "petals": 70}}]})",
                  problems);
  ASSERT_TRUE(doc) << format_problem(problems.list().at(0));
  const auto& ops = doc->operations;
  ASSERT_EQ(ops.size(), 4u);
  const auto* yaw = std::get_if<RotateOp>(&ops[0].action);
  ASSERT_NE(yaw, nullptr);
  EXPECT_EQ(yaw->yaw, 10);
  EXPECT_EQ(yaw->pitch, 0);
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
  EXPECT_EQ(doc->components[0].kind, ComponentKind::Column);
}

TEST(ReadDocument, ReadsALabellumProfileWithItsRipple) {
  Problems problems;
  auto doc = read(R"({"format": "orchid/1", "components": [{"id": "lip", "kind": "labellum",
    "ripple": {"height": 1.2, "count": 10}, "profile": [[-8, -3], [-3, -19], [0, -20], [3, -19], [8, -3]]}]})",
                  problems);
  ASSERT_TRUE(doc);
  EXPECT_EQ(doc->components[0].surface, SurfaceKind::Profile);
  EXPECT_EQ(doc->components[0].ripple_count, 10);
  EXPECT_NE(only_problem(R"({"format": "orchid/1", "components": [{"id": "p", "kind": "petal",
    "profile": [[-8, -3], [0, -20], [8, -3]]}]})").message.find("labellum only"), std::string::npos);
}

TEST(ReadDocument, ReadsAThreeStrokeSepalWithItsModifiers) {
  Problems problems;
  auto doc = read(R"({"format": "orchid/1", "components": [{"id": "s", "kind": "sepal",
    "axis": [[0, 4], [0, 40]], "left": [[0, 4], [-9, 20], [0, 40]], "right": [[0, 4], [9, 20], [0, 40]],
    "modifiers": [{"across": 0.5, "curve": [[-1, 2], [0, 0], [1, 2]]}, {"along": [[0, 0], [0.7, 3], [1, 1]]}]}]})",
                  problems);
  ASSERT_TRUE(doc);
  const Component& c = doc->components[0];
  EXPECT_EQ(c.surface, SurfaceKind::ThreeStroke);
  EXPECT_EQ(c.left.points.size(), 3u);
  ASSERT_EQ(c.modifiers.size(), 2u);
  EXPECT_EQ(c.modifiers[0].kind, Modifier::Kind::Across);
  EXPECT_EQ(c.modifiers[1].kind, Modifier::Kind::Along);
}

TEST(ReadDocument, RefusesHalfAThreeStrokePartOrOneMixedWithAnOutline) {
  EXPECT_NE(only_problem(R"({"format": "orchid/1", "components": [{"id": "s", "kind": "sepal",
    "axis": [[0, 4], [0, 40]], "left": [[0, 4], [-9, 20], [0, 40]]}]})").message.find("needs \"right\""),
            std::string::npos);
  EXPECT_NE(only_problem(R"({"format": "orchid/1", "components": [{"id": "s", "kind": "cutout",
    "axis": [[0, 4], [0, 40]], "left": [[0, 4], [-9, 20], [0, 40]], "right": [[0, 4], [9, 20], [0, 40]]}]})")
                .message.find("make sepals and petals"),
            std::string::npos);
}

TEST(LoadSource, TellsAMissingFileFromBadData) {
  Problems problems;
  EXPECT_FALSE(read_document_file("/nonexistent/doc.json", problems));
  EXPECT_EQ(problems.worst(), ProblemKind::CannotOpen);
}

TEST(LoadSource, RefusesAFileOverTheSizeLimit) {
  Problems problems;
  EXPECT_FALSE(load_source("/proc/self/exe", 16, problems));
  EXPECT_EQ(problems.worst(), ProblemKind::BadInput);
}

}  // namespace
}  // namespace orchid

#include "document/read_document.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <fstream>
#include <variant>

#include "documents.h"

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


TEST(ReadDocument, ReadsEveryCutoutField) {
  Problems problems;
  auto doc = test::read(kGood, problems);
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
  const Problem p = test::only_read(R"({"format": "orchid/1", "components": [
    {"id": "m", "kind": "cutout", "outline": [[0,0],[1,0],[0,1]], "sanp": false}]})");
  EXPECT_EQ(p.line, 2u);
  EXPECT_EQ(p.column, 67u);
  EXPECT_EQ(p.component, "m");
  EXPECT_NE(p.message.find("did you mean \"snap\""), std::string::npos) << p.message;
}

TEST(ReadDocument, NamesTheComponentAndPointOfAWrongNumber) {
  const Problem p = test::only_read(R"({"format": "orchid/1", "components": [
    {"id": "m", "kind": "cutout", "outline": [[0,0],[1,"x"],[0,1]]}]})");
  EXPECT_EQ(p.line, 2u);
  EXPECT_EQ(p.column, 56u);  // the "x"
  EXPECT_EQ(p.component, "m");
  EXPECT_NE(p.message.find("point 1"), std::string::npos) << p.message;
}

TEST(ReadDocument, RefusesUnknownKindsBadIdsAndDuplicateIds) {
  EXPECT_NE(test::only_read(R"({"format": "orchid/1", "components": [{"id": "m", "kind": "leaf", "outline": [[0,0],[1,0],[0,1]]}]})")
                .message.find("unknown kind"),
            std::string::npos);
  EXPECT_NE(test::only_read(R"({"format": "orchid/1", "components": [{"id": "m m", "kind": "cutout", "outline": [[0,0],[1,0],[0,1]]}]})")
                .message.find("\"id\" must be"),
            std::string::npos);
  const Problem dup = test::only_read(R"({"format": "orchid/1", "components": [
      {"id": "m", "kind": "cutout", "outline": [[0,0],[1,0],[0,1]]},
      {"id": "m", "kind": "cutout", "outline": [[0,0],[1,0],[0,1]]}]})");
  EXPECT_EQ(dup.line, 3u);
  EXPECT_NE(dup.message.find("duplicate id"), std::string::npos);
}

TEST(ReadDocument, RefusesAWrongFormatUnitsAndLayer) {
  EXPECT_NE(test::only_read(R"({"format": "orchid/2", "components": [{"id": "m", "kind": "cutout", "outline": [[0,0],[1,0],[0,1]]}]})")
                .message.find("unsupported format"),
            std::string::npos);
  EXPECT_NE(test::only_read(R"({"format": "orchid/1", "units": "in", "components": [{"id": "m", "kind": "cutout", "outline": [[0,0],[1,0],[0,1]]}]})")
                .message.find("unknown units"),
            std::string::npos);
  EXPECT_NE(test::only_read(R"({"format": "orchid/1", "components": [{"id": "m", "kind": "cutout", "layer": 1.5, "outline": [[0,0],[1,0],[0,1]]}]})")
                .message.find("whole number"),
            std::string::npos);
  EXPECT_NE(test::only_read(R"({"format": "orchid/1", "components": [{"id": "m", "kind": "cutout", "detail": -1, "outline": [[0,0],[1,0],[0,1]]}]})")
                .message.find("positive"),
            std::string::npos);
}

TEST(ReadDocument, AcceptsAWholeNumberWrittenWithAFraction) {
  Problems problems;
  auto doc = test::read(R"({"format": "orchid/1", "components": [{"id": "m", "kind": "cutout", "layer": 2.0,
                      "outline": [[0,0],[1,0],[0,1]]}]})", problems);
  ASSERT_TRUE(doc);
  EXPECT_EQ(doc->components[0].layer, 2);
}

TEST(ReadDocument, RefusesACoordinateFartherThanAKilometreInItsUnits) {
  const Problem p = test::only_read(R"({"format": "orchid/1", "units": "cm", "components": [
      {"id": "far", "kind": "cutout", "outline": [[0,0],[1e6,0],[0,1]]}]})");
  EXPECT_EQ(p.component, "far");
  EXPECT_EQ(p.line, 2u);
  EXPECT_NE(p.message.find("at most 100000 cm"), std::string::npos) << p.message;
}

TEST(ReadDocument, ReportsEveryProblemNotJustTheFirst) {
  Problems problems;
  EXPECT_FALSE(test::read(R"({"format": "orchid/1", "colour": 1, "components": [
      {"id": "a", "kind": "cutout"}, {"kind": "cutout", "outline": [[0,0],[1,0],[0,1]]}]})",
                    problems));
  EXPECT_EQ(problems.size(), 3u);  // unknown key, missing outline, missing id
}

TEST(ReadDocument, SaysWhatIsNotSupportedYet) {
  const Problem p = test::only_read(R"({"format": "orchid/1", "components": [
      {"id": "c", "kind": "column", "outline": [[0,0],[1,0],[0,1]], "material": {"bump": {"from": "texture"}}}]})");
  EXPECT_NE(p.message.find("not supported"), std::string::npos);
}

TEST(ReadDocumentFile, TellsAMissingFileFromBadData) {
  Problems problems;
  EXPECT_FALSE(read_document_file("/nonexistent/doc.json", problems));
  EXPECT_EQ(problems.worst(), ProblemKind::CannotOpen);
}

TEST(ReadDocument, ReadsTheDocumentsOperationsInOrder) {
  Problems problems;
  auto doc = test::read(R"({"format": "orchid/1", "components": [{"id": "c", "kind": "cutout", "outline": [[0,0],[1,0],[0,1]]}],
    "operations": [{"mirror": {"component": "c", "as": "d"}}, {"fold": {"component": "c", "at": [0.2, 0.2], "angle": 5}}]})",
                  problems);
  ASSERT_TRUE(doc);
  ASSERT_EQ(doc->operations.size(), 2u);
  EXPECT_TRUE(std::holds_alternative<MirrorOp>(doc->operations[0].action));
  EXPECT_TRUE(std::holds_alternative<FoldOp>(doc->operations[1].action));
  EXPECT_EQ(doc->operations[1].source, doc->source);
}

// `text` as an operations file, read back.
std::optional<std::vector<Operation>> read_ops(const std::string& text, Problems& problems) {
  const std::string path = testing::TempDir() + "read_document_test.ops.json";
  std::ofstream(path, std::ios::binary) << text;
  auto ops = read_ops_file(path, problems);
  std::remove(path.c_str());
  return ops;
}

// Review finding 10: these said "invalid JSON ... last read: '<'".
TEST(ReadOpsFile, SaysThatAnSvgIsNotAnOperationsFile) {
  Problems problems;
  EXPECT_FALSE(read_ops("<?xml version=\"1.0\"?>\n<svg xmlns=\"http://www.w3.org/2000/svg\"/>\n", problems));
  ASSERT_EQ(problems.size(), 1u);
  EXPECT_EQ(problems.list()[0].line, 1u);
  EXPECT_NE(problems.list()[0].message.find("--ops takes a JSON operations file"), std::string::npos);
  EXPECT_NE(problems.list()[0].message.find("<metadata>"), std::string::npos);
}

TEST(ReadDocument, SaysThatUtf16IsNotReadAndToSaveAsUtf8) {
  const std::string svg = "<svg/>";
  std::string le = "\xFF\xFE", be = "\xFE\xFF", bare;
  for (char c : svg) le += std::string{c, '\0'}, be += std::string{'\0', c}, bare += std::string{c, '\0'};
  for (const std::string& text : {le, be, bare, std::string("{\0\"\0", 4)}) {
    Problems problems;
    EXPECT_FALSE(read_document(SourceFile("d.svg", text), problems));
    ASSERT_EQ(problems.size(), 1u);
    EXPECT_EQ(problems.list()[0].message, "the file is UTF-16, which is not read: save it as UTF-8");
    EXPECT_EQ(problems.list()[0].column, 1u);
  }
  Problems problems;
  EXPECT_FALSE(read_ops(le, problems));
  EXPECT_EQ(problems.list().at(0).message, "the file is UTF-16, which is not read: save it as UTF-8");
}

TEST(ReadOpsFile, ReadsTheOperationsOfAnOrchidOpsFile) {
  Problems problems;
  const auto ops = read_ops(R"({"format": "orchid-ops/1", "operations": [{"rotate": {"component": "c", "pitch": 20}}]})", problems);
  ASSERT_TRUE(ops) << format_problem(problems.list().at(0));
  ASSERT_EQ(ops->size(), 1u);
  EXPECT_EQ((*ops)[0].source->path(), testing::TempDir() + "read_document_test.ops.json");
}

TEST(ReadOpsFile, RefusesAnotherFormatOrAFileWithoutOperations) {
  Problems problems;
  EXPECT_FALSE(read_ops(R"({"format": "orchid/1", "operation": []})", problems));
  ASSERT_EQ(problems.size(), 3u);
  EXPECT_EQ(problems.list()[0].message, "unsupported format \"orchid/1\" (an operations file is \"orchid-ops/1\")");
  EXPECT_EQ(problems.list()[1].message, "an operations file needs \"operations\"");
  EXPECT_EQ(problems.list()[2].message, "unknown key \"operation\" in an operations file (did you mean \"operations\"?)");
}

// The one problem of a document named `name` (a JSON string's contents), or "" if none.
std::string name_problem(const std::string& name) {
  Problems problems;
  test::read(R"({"format": "orchid/1", "name": ")" + name +
                 R"(", "components": [{"id": "m", "kind": "cutout", "outline": [[0,0],[1,0],[0,1]]}]})",
             problems);
  return problems.empty() ? "" : problems.list()[0].message;
}

std::string repeated(const std::string& s, int n) {
  std::string out;
  for (int i = 0; i < n; ++i) out += s;
  return out;
}

TEST(ReadDocument, CountsTheNameInCharactersNotBytes) {
  EXPECT_EQ(name_problem(repeated("\u00e9", 128)), "");  // 256 bytes
  EXPECT_EQ(name_problem(repeated("\u00e9", 65)), "");   // 130 bytes
  EXPECT_EQ(name_problem(repeated("\\ud83c\\udf38", 128)), "");  // 512 bytes
  EXPECT_EQ(name_problem(repeated("\u00e9", 129)), "\"name\" must be 1 to 128 characters, not 129");
  EXPECT_EQ(name_problem(""), "\"name\" must be 1 to 128 characters, not 0");
}

TEST(ReadDocument, RefusesControlCharactersInTheNameWithTheirPlace) {
  EXPECT_EQ(name_problem("ab\\u0007"), "\"name\" has a control character (at byte 2)");
  EXPECT_EQ(name_problem("\\u007f"), "\"name\" has a control character (at byte 0)");
  EXPECT_EQ(name_problem("tab\\there"), "\"name\" has a control character (at byte 3)");
}

// Review finding 2: convert wrote such a name into an SVG that Inkscape refuses to open
// (XML 1.0's Char has no U+FFFE nor U+FFFF, not even as a character reference).
TEST(ReadDocument, RefusesTheNoncharactersXmlCannotHoldInTheName) {
  EXPECT_EQ(name_problem("ab\\ufffe"), "\"name\" has the noncharacter U+FFFE (at byte 2), which XML and so SVG cannot hold");
  EXPECT_EQ(name_problem("\\uffff"), "\"name\" has the noncharacter U+FFFF (at byte 0), which XML and so SVG cannot hold");
  EXPECT_EQ(name_problem("\\ufffd\\uefbf"), "");  // the replacement character and its neighbours are fine
}

TEST(ReadDocument, QuotesAndCutsEchoedUnitsAndIds) {
  const Problem units = test::only_read(R"({"format": "orchid/1", "units": "\u001b]0;x\u0007", "components": [
    {"id": "m", "kind": "cutout", "outline": [[0,0],[1,0],[0,1]]}]})");
  EXPECT_EQ(units.message, "unknown units \"\\x1b]0;x\\x07\" (expected \"mm\", \"cm\", \"m\" or \"px\")");
  const Problem id = test::only_read(R"({"format": "orchid/1", "components": [
    {"id": ")" + std::string(100000, 'i') + R"(", "kind": "cutout", "outline": [[0,0],[1,0],[0,1]]}]})");
  EXPECT_EQ(id.message, "\"id\" must be 1 to 64 letters, digits, '_' or '-', not \"" + std::string(64, 'i') +
                            "\"... (100000 bytes)");
}

}  // namespace
}  // namespace orchid

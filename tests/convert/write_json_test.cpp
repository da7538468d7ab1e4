// The orchid/1 writer: every sample, and a document with every kind of field and
// operation, read, written and read again is the same Document, and written again the
// same bytes.
#include "convert/write_json.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <string>
#include <vector>

#include "convert/json_format.h"
#include "document/color.h"
#include "document/read_document.h"
#include "documents.h"
#include "same_document.h"

namespace orchid {
namespace {

// `doc` written, read back (failing the test on any problem) and compared; the text
// written again from what was read must be the same bytes.
void expect_round_trip(const Document& doc) {
  const std::string text = write_document_json(doc);
  Problems problems;
  auto again = read_document(SourceFile("written.json", text), problems);
  ASSERT_TRUE(again) << (problems.list().empty() ? text : format_problem(problems.list().front())) << "\n" << text;
  test::expect_same_document(doc, *again);
  EXPECT_EQ(write_document_json(*again), text);
}

TEST(WriteDocumentJson, EverySampleReadsBackAsTheSameDocument) {
  std::vector<std::filesystem::path> files;
  for (const auto& e : std::filesystem::recursive_directory_iterator(ORCHID_TEST_SAMPLES_DIR))
    if (e.path().extension() == ".json" && e.path().string().find(".ops.") == std::string::npos &&
        e.path().filename() != "gallery.json")
      files.push_back(e.path());
  ASSERT_GE(files.size(), 20u);
  for (const auto& f : files) {
    SCOPED_TRACE(f.string());
    Problems problems;
    auto doc = read_document_file(f.string(), problems);
    ASSERT_TRUE(doc);
    expect_round_trip(*doc);
  }
}

TEST(WriteDocumentJson, WritesEveryFieldAndEveryKindOfOperation) {
  Problems problems;
  auto doc =
      test::read(R"({"format": "orchid/1", "name": "a \"quoted\" name, \u00e9", "units": "cm", "head": [0.1, -2e-7],
    "components": [
      {"id": "s", "kind": "sepal", "detail": 0.25, "layer": 5, "snap": false, "material": {"color": "#0a7FfE"},
       "axis": [[0, 0.4], [0, 4]], "left": [[0, 0.4], [-0.9, 2], [0, 4]], "right": [[0, 0.4], [0.9, 2], [0, 4]],
       "modifiers": [{"across": 0.3, "curve": [[-1, 0.2], [1, 0.2]]}, {"along": [[0, 0], [1, 0.1]]}]},
      {"id": "lip", "kind": "labellum", "ripple": {"height": 0.12, "count": 7}, "depth": 0.4,
       "profile": [[-0.8, -0.3], [0, -2], [0.8, -0.3]]},
      {"id": "c", "kind": "column", "outline": [[-0.2, 0], [0.2, 0], [0, 0.7]]},
      {"id": "p", "kind": "petal", "outline": [[[-3, 1], [-3, 2], [-1, 2]], [[-1, 2], [-3, 1]]]}],
    "operations": [
      {"fold": {"component": "p", "at": [-2.5, 1.6], "drag": [0.3, -0.2], "arc": 0.7, "rigidity": 0.2, "law": "isometric"}},
      {"fold": {"component": "p", "at": [-2.5, 1.6], "angle": -12.5}},
      {"crease": {"component": "s", "line": [[-1, 3], [0, 3.1], [1, 3]], "side": [0, 3.5], "angle": 20}},
      {"rotate": {"component": "lip", "yaw": 10, "pitch": -15}},
      {"rotate": {"component": "c", "trackball": {"from": [0, 1], "to": [0.5, 1]}}},
      {"mirror": {"component": "p", "as": "p2"}},
      {"arrange": {"sepal": "s", "petal": "p", "sepals": 120, "petals": 75.5}}]})",
                 problems);
  ASSERT_TRUE(doc);
  expect_round_trip(*doc);
  const std::string text = write_document_json(*doc);
  EXPECT_NE(text.find(R"("name": "a \"quoted\" name, é")"), std::string::npos) << text;
  EXPECT_NE(text.find(R"("color": "#0a7ffe")"), std::string::npos) << text;
  EXPECT_NE(text.find(R"("head": [0.1, -2e-07])"), std::string::npos) << text;
  // The outline drawn in two strokes is written joined, as one.
  EXPECT_NE(text.find(R"("outline": [[-3, 1], [-3, 2], [-1, 2]])"), std::string::npos) << text;
}

TEST(WriteDocumentJson, LeavesOutFieldsAtTheirDefault) {
  Problems problems;
  auto doc = test::read(
      R"({"format": "orchid/1", "components": [{"id": "c", "kind": "cutout", "outline": [[0, 0], [1, 0], [0, 1]]}]})",
      problems);
  ASSERT_TRUE(doc);
  EXPECT_EQ(write_document_json(*doc),
            "{\n  \"format\": \"orchid/1\", \"name\": \"f\", \"units\": \"mm\", \"head\": [0, 0],\n"
            "  \"components\": [\n    {\"id\": \"c\", \"kind\": \"cutout\",\n"
            "      \"outline\": [[0, 0], [1, 0], [0, 1]]}\n  ]\n}\n");
}

TEST(JsonNumber, IsTheShortestTextThatReadsBackTheSame) {
  EXPECT_EQ(json_number(30), "30");
  EXPECT_EQ(json_number(-0.5), "-0.5");
  EXPECT_EQ(json_number(0.1 + 0.2), "0.30000000000000004");
  EXPECT_EQ(json_number(1e-7), "1e-07");
  EXPECT_EQ(json_number(123456789012), "123456789012");
  for (double x : {0.1, 1.0 / 3, 2.5e-300, 1.7976931348623157e308, -4.4e-5})
    EXPECT_EQ(std::stod(json_number(x)), x) << json_number(x);
}

TEST(JsonString, EscapesQuotesBackslashesAndControls) {
  EXPECT_EQ(json_string("a\"b\\c\n\x01"), "\"a\\\"b\\\\c\\u000a\\u0001\"");
  EXPECT_EQ(json_string("p\u00e9tale"), "\"p\u00e9tale\"");
}

TEST(ColorToHex, IsTheInverseOfColorFromHexForEveryChannelValue) {
  char hex[8];
  for (int v = 0; v < 256; ++v) {
    std::snprintf(hex, sizeof hex, "#%02x%02x%02x", v, 255 - v, (v * 7) % 256);
    EXPECT_EQ(color_to_hex(*color_from_hex(hex)), hex);
  }
}

}  // namespace
}  // namespace orchid

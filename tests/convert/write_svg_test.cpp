// The Inkscape SVG writer: the page in document units with y flipped, a layer for each
// run of one kind, components as groups carrying their fields, operations in metadata.
#include "convert/write_svg.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <string>
#include <vector>

#include "document/read_document.h"
#include "documents.h"
#include "same_document.h"

namespace orchid {
namespace {

std::string svg_of(const std::string& text) {
  Problems problems;
  auto doc = test::read(text, problems);
  EXPECT_TRUE(doc);
  return doc ? write_document_svg(*doc) : "";
}

std::size_t count(const std::string& text, const std::string& what) {
  std::size_t n = 0;
  for (std::size_t at = text.find(what); at != std::string::npos; at = text.find(what, at + 1)) ++n;
  return n;
}

const char* const kTwoKinds = R"({"format": "orchid/1", "name": "a <b> & \"c\"", "head": [1, 2], "components": [
  {"id": "s1", "kind": "sepal", "outline": [[0, 0], [10, 0], [0, 20]], "material": {"color": "#ff8000"}},
  {"id": "s2", "kind": "sepal", "outline": [[0, 0], [-10, 0], [0, 20]], "layer": 4, "detail": 0.5},
  {"id": "layer-petals", "kind": "petal", "axis": [[0, 0], [0, -10]], "left": [[0, 0], [-3, -5], [0, -10]],
   "right": [[0, 0], [3, -5], [0, -10]], "modifiers": [{"along": [[0, 0], [1, 2]]}]},
  {"id": "s3", "kind": "sepal", "snap": false, "outline": [[20, 0], [30, 0], [20, 5]]}],
  "operations": [{"fold": {"component": "s1", "at": [2, 2], "angle": 30}}]})";

TEST(WriteDocumentSvg, MakesThePageTheDrawingInDocumentUnitsWithAMargin) {
  const std::string svg = svg_of(kTwoKinds);
  // x from -10 to 30 and y from -10 to 20, with 5% of 40 round them: user y is -y.
  EXPECT_NE(svg.find(R"(width="44mm" height="34mm" viewBox="-12 -22 44 34")"), std::string::npos) << svg;
  EXPECT_NE(svg.find(R"(data-orchid-units="mm" data-orchid-head="1 2")"), std::string::npos) << svg;
  EXPECT_NE(svg.find(R"(data-orchid-name="a &lt;b&gt; &amp; &quot;c&quot;")"), std::string::npos) << svg;
  EXPECT_NE(svg.find(R"(xmlns:inkscape="http://www.inkscape.org/namespaces/inkscape")"), std::string::npos);
  EXPECT_NE(svg.find(R"(xmlns:sodipodi="http://sodipodi.sourceforge.net/DTD/sodipodi-0.dtd")"), std::string::npos);
}

TEST(WriteDocumentSvg, WritesStrokesAsPathsInUserSpaceWithYDown) {
  const std::string svg = svg_of(kTwoKinds);
  EXPECT_NE(svg.find(R"(<path id="s1-outline" d="M 0,0 L 10,0 0,-20 Z" data-orchid-stroke="outline")"),
            std::string::npos)
      << svg;
  EXPECT_NE(svg.find(R"(d="M 0,0 L 0,10" data-orchid-stroke="axis")"), std::string::npos) << svg;
  EXPECT_NE(svg.find(R"(d="M 0,0 L -3,5 0,10" data-orchid-stroke="left")"), std::string::npos) << svg;
  EXPECT_EQ(count(svg, "<path "), 6u);
}

TEST(WriteDocumentSvg, PutsEachRunOfOneKindInALayerKeepingTheOrder) {
  const std::string svg = svg_of(kTwoKinds);
  EXPECT_EQ(count(svg, R"(inkscape:groupmode="layer")"), 3u);
  const std::size_t sepals = svg.find(R"(inkscape:label="sepals" id="layer-sepals")");
  // The petal's id is "layer-petals": its layer takes the next free id.
  const std::size_t petals = svg.find(R"(inkscape:label="petals" id="layer-petals-2")");
  const std::size_t more = svg.find(R"(inkscape:label="sepals" id="layer-sepals-2")");
  ASSERT_NE(sepals, std::string::npos) << svg;
  ASSERT_NE(petals, std::string::npos) << svg;
  ASSERT_NE(more, std::string::npos) << svg;
  EXPECT_LT(sepals, svg.find(R"(<g id="s2")"));
  EXPECT_LT(svg.find(R"(<g id="s2")"), petals);
  EXPECT_LT(petals, more);
  EXPECT_LT(more, svg.find(R"(<g id="s3")"));
}

TEST(WriteDocumentSvg, GivesEachComponentItsFields) {
  const std::string svg = svg_of(kTwoKinds);
  EXPECT_NE(svg.find(R"(<g id="s1" data-orchid-kind="sepal" data-orchid-layer="0" data-orchid-snap="true" )"
                     R"(data-orchid-color="#ff8000">)"),
            std::string::npos)
      << svg;
  EXPECT_NE(svg.find(R"(<g id="s2" data-orchid-kind="sepal" data-orchid-layer="4" data-orchid-snap="true" )"
                     R"(data-orchid-detail="0.5">)"),
            std::string::npos)
      << svg;
  EXPECT_NE(svg.find(R"(data-orchid-snap="false")"), std::string::npos);
  EXPECT_NE(svg.find(R"(data-orchid-modifiers='[{"along": [[0, 0], [1, 2]]}]')"), std::string::npos) << svg;
}

TEST(WriteDocumentSvg, PutsTheOperationsInMetadataAsCdata) {
  const std::string svg = svg_of(kTwoKinds);
  EXPECT_NE(svg.find(R"(<metadata id="orchid-operations"><![CDATA[{"format": "orchid-ops/1", "operations": )"
                     R"([{"fold": {"component": "s1", "at": [2, 2], "angle": 30}}]}]]></metadata>)"),
            std::string::npos)
      << svg;
  EXPECT_EQ(
      svg_of(
          R"({"format": "orchid/1", "components": [{"id": "c", "kind": "cutout", "outline": [[0, 0], [1, 0], [0, 1]]}]})")
          .find("<metadata"),
      std::string::npos);
}

TEST(WriteDocumentSvg, WritesAProfileLabellumsRippleAndDepth) {
  const std::string svg = svg_of(R"({"format": "orchid/1", "components": [{"id": "lip", "kind": "labellum",
    "ripple": {"height": 1.2, "count": 10}, "depth": 0.5, "profile": [[-8, -3], [0, -20], [8, -3]]}]})");
  EXPECT_NE(svg.find(R"(data-orchid-ripple-height="1.2" data-orchid-ripple-count="10" data-orchid-depth="0.5")"),
            std::string::npos)
      << svg;
  EXPECT_NE(svg.find(R"(d="M -8,3 L 0,20 8,3" data-orchid-stroke="profile")"), std::string::npos) << svg;
  EXPECT_NE(svg.find(R"(inkscape:label="labellum")"), std::string::npos);
}

TEST(WriteDocumentSvg, WritesAMetreDocumentsPageInCentimetres) {
  const std::string svg = svg_of(R"({"format": "orchid/1", "units": "m", "components": [
    {"id": "c", "kind": "cutout", "outline": [[0, 0], [1, 0], [0, 2]]}]})");
  EXPECT_NE(svg.find(R"(width="120cm" height="220cm" viewBox="-0.1 -2.1 1.2 2.2" data-orchid-units="m")"),
            std::string::npos)
      << svg;
}

// The samples, as documents; those with modifiers (data-orchid-modifiers) or without.
std::vector<Document> samples(bool with_modifiers) {
  std::vector<Document> out;
  for (const auto& e : std::filesystem::recursive_directory_iterator(ORCHID_TEST_SAMPLES_DIR)) {
    if (e.path().extension() != ".json" || e.path().string().find(".ops.") != std::string::npos) continue;
    Problems problems;
    auto doc = read_document_file(e.path().string(), problems);
    if (!doc) continue;  // not a document (a gallery manifest)
    bool modifiers = false;
    for (const Component& c : doc->components) modifiers = modifiers || !c.modifiers.empty();
    if (modifiers == with_modifiers) out.push_back(std::move(*doc));
  }
  return out;
}

void expect_reads_back(const Document& doc) {
  SCOPED_TRACE(doc.name + " in " + units_name(doc.units));
  const std::string svg = write_document_svg(doc);
  Problems problems;
  auto again = read_document(SourceFile(doc.name + ".svg", svg), problems);
  ASSERT_TRUE(again) << (problems.list().empty() ? svg : format_problem(problems.list().front()));
  test::expect_same_document(doc, *again);
}

TEST(WriteDocumentSvg, EverySampleReadsBackAsTheSameDocument) {
  const auto docs = samples(false);
  EXPECT_GE(docs.size(), 15u);
  for (const Document& doc : docs) expect_reads_back(doc);
  Problems problems;
  auto mixed = test::read(kTwoKinds, problems);
  ASSERT_TRUE(mixed);
  mixed->components[2].modifiers.clear();
  expect_reads_back(*mixed);  // the petal's layer id taken, a kind's second layer, quotes in the name
  for (const char* units : {"cm", "m", "px"}) {
    auto doc = test::read(std::string(R"({"format": "orchid/1", "units": ")") + units +
                              R"(", "head": [0.3, -0.1], "components": [
      {"id": "c", "kind": "cutout", "outline": [[0.1, 0.2], [1.7, 0.3], [0.4, 2.9]]}]})",
                          problems);
    ASSERT_TRUE(doc);
    if (std::string(units) != "m") {  // a page in the document's own unit is its number
      expect_reads_back(*doc);
      continue;
    }
    // A metre page is in cm, which the reader turns into metres through millimetres: its
    // scale is 1 within a rounding, not exactly.
    auto again = read_document(SourceFile("f.svg", write_document_svg(*doc)), problems);
    ASSERT_TRUE(again) << units;
    const auto& a = doc->components[0].outline.points;
    const auto& b = again->components[0].outline.points;
    ASSERT_EQ(a.size(), b.size());
    for (std::size_t i = 0; i < a.size(); ++i) {
      EXPECT_NEAR(a[i].x, b[i].x, 1e-15) << units;
      EXPECT_NEAR(a[i].y, b[i].y, 1e-15) << units;
    }
  }
}

TEST(WriteDocumentSvg, EverySampleWithModifiersReadsBackAsTheSameDocument) {
  EXPECT_GE(samples(true).size(), 4u);
  for (const Document& doc : samples(true)) expect_reads_back(doc);
}

TEST(WriteDocumentSvg, IsTheSameBytesEveryTime) { EXPECT_EQ(svg_of(kTwoKinds), svg_of(kTwoKinds)); }

}  // namespace
}  // namespace orchid

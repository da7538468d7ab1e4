// The fold analysis as JSON ("orchid-analysis/1") and as an SVG picture, for a card
// (a rectangle: the default axis) and a dumbbell (one axis across the neck).
#include "export/analysis_writer.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "document/read_document.h"
#include "geometry/polyline.h"
#include "shapes.h"

namespace orchid {
namespace {

std::string json_points(const std::vector<Vec2>& points) {
  nlohmann::json out = nlohmann::json::array();
  for (Vec2 p : points) out.push_back({p.x, p.y});
  return out.dump();
}

// The flower of the document `text` (a file "f.json"), failing the test if it is refused.
Flower built(const std::string& text) {
  Problems problems;
  auto doc = read_document(SourceFile("f.json", text), problems);
  EXPECT_TRUE(doc.has_value());
  auto flower = build_flower(*doc, problems);
  EXPECT_TRUE(flower.has_value()) << (problems.empty() ? "" : format_problem(problems.list()[0]));
  return *flower;
}

// A card and a dumbbell, in millimetres; the dumbbell's left disc folded.
Flower card_and_dumbbell(const std::string& name = "pair") {
  const std::string text = R"({"format": "orchid/1", "name": )" + nlohmann::json(name).dump() + R"(,
    "components": [
      {"id": "card", "kind": "petal", "outline": [[-40, 0], [-20, 0], [-20, 10], [-40, 10]]},
      {"id": "bell", "kind": "cutout", "detail": 0.7, "outline": )" +
                           json_points(test::dumbbell(0.7)) + R"(}],
    "operations": [{"fold": {"component": "bell", "at": [-15, 0], "angle": 30}}]})";
  return built(text);
}

std::size_t count(const std::string& text, const std::string& what) {
  std::size_t n = 0;
  for (std::size_t at = text.find(what); at != std::string::npos; at = text.find(what, at + 1)) ++n;
  return n;
}

std::string svg_number(double x) {
  char b[32];
  std::snprintf(b, sizeof b, "%.3f", x == 0 ? 0.0 : x);
  return b;
}

// Elements nested and closed, attributes quoted, and no bare '<' or '&' in text or values.
::testing::AssertionResult well_formed_xml(const std::string& xml) {
  auto entity_ok = [&](std::size_t at) {
    for (const char* e : {"&amp;", "&lt;", "&gt;", "&quot;", "&apos;"})
      if (xml.compare(at, std::char_traits<char>::length(e), e) == 0) return true;
    return false;
  };
  std::vector<std::string> open;
  std::size_t i = 0, roots = 0;
  while (i < xml.size()) {
    if (xml[i] == '&' && !entity_ok(i)) return ::testing::AssertionFailure() << "a bare & at " << i;
    if (xml[i] != '<') {
      ++i;
      continue;
    }
    const std::size_t end = xml.find('>', i);
    if (end == std::string::npos) return ::testing::AssertionFailure() << "a tag at " << i << " is not closed";
    const std::string tag = xml.substr(i + 1, end - i - 1);
    i = end + 1;
    if (tag.front() == '?') continue;  // the XML declaration
    if (tag.front() == '/') {
      if (open.empty() || open.back() != tag.substr(1))
        return ::testing::AssertionFailure()
               << "</" << tag.substr(1) << "> closes " << (open.empty() ? "nothing" : open.back());
      open.pop_back();
      continue;
    }
    const std::size_t name_end = std::min(tag.find_first_of(" /"), tag.size());
    const std::string name = tag.substr(0, name_end);
    if (open.empty()) ++roots;
    // Attributes: name="value", values without '<' and with only known entities.
    std::size_t k = name_end;
    while (k < tag.size()) {
      if (tag[k] == ' ' || (tag[k] == '/' && k + 1 == tag.size())) {
        ++k;
        continue;
      }
      const std::size_t eq = tag.find("=\"", k);
      if (eq == std::string::npos) return ::testing::AssertionFailure() << "an unquoted attribute in <" << tag << ">";
      const std::size_t close = tag.find('"', eq + 2);
      if (close == std::string::npos) return ::testing::AssertionFailure() << "an unclosed value in <" << tag << ">";
      if (tag.find('<', eq) < close) return ::testing::AssertionFailure() << "a '<' in a value of <" << name << ">";
      k = close + 1;
    }
    if (tag.back() != '/') open.push_back(name);
  }
  if (!open.empty()) return ::testing::AssertionFailure() << "<" << open.back() << "> is never closed";
  if (roots != 1) return ::testing::AssertionFailure() << roots << " root elements";
  return ::testing::AssertionSuccess();
}

TEST(WellFormedXml, CatchesWhatItIsFor) {  // the checker the SVG tests lean on
  EXPECT_TRUE(well_formed_xml("<?xml version=\"1.0\"?>\n<a x=\"1\"><b/>t &amp; u</a>\n"));
  EXPECT_FALSE(well_formed_xml("<a><b></a>"));
  EXPECT_FALSE(well_formed_xml("<a>t & u</a>"));
  EXPECT_FALSE(well_formed_xml("<a x=1></a>"));
  EXPECT_FALSE(well_formed_xml("<a></a><a></a>"));
}

TEST(WriteAnalysisJson, HasTheFormatUnitsAndEveryPartInOrder) {
  const Flower flower = card_and_dumbbell();
  const auto j = nlohmann::json::parse(write_analysis_json(flower));
  EXPECT_EQ(j["format"], "orchid-analysis/1");
  EXPECT_EQ(j["units"], "mm");
  ASSERT_EQ(j["components"].size(), 2u);
  EXPECT_EQ(j["components"][0]["id"], "card");
  EXPECT_EQ(j["components"][1]["id"], "bell");
  EXPECT_EQ(j["components"][0]["surface"], "cutout");
}

TEST(WriteAnalysisJson, GivesACardItsDefaultAxisAndOneWholeArea) {
  const auto card = nlohmann::json::parse(write_analysis_json(card_and_dumbbell()))["components"][0];
  ASSERT_EQ(card["fold_axes"].size(), 1u);
  EXPECT_EQ(card["fold_axes"][0]["kind"], "default");
  EXPECT_EQ(card["fold_axes"][0]["id"], 0);
  ASSERT_EQ(card["foldable_areas"].size(), 1u);
  EXPECT_TRUE(card["foldable_areas"][0]["parent"].is_null());
  EXPECT_NEAR(card["foldable_areas"][0]["area"].get<double>(), 200.0, 1e-6);  // 20 by 10 mm
  EXPECT_TRUE(card["folds"].empty());
}

TEST(WriteAnalysisJson, GivesADumbbellOneAxisAcrossTheNeck) {
  const auto bell = nlohmann::json::parse(write_analysis_json(card_and_dumbbell()))["components"][1];
  ASSERT_EQ(bell["fold_axes"].size(), 1u);
  const auto& axis = bell["fold_axes"][0];
  EXPECT_EQ(axis["from"].size(), 2u);
  const double mid_x = (axis["from"][0].get<double>() + axis["to"][0].get<double>()) / 2;
  EXPECT_LT(std::fabs(mid_x), 6.0);  // in the neck, not in a disc
  // The axis cuts the part in two: an area each side, together the whole.
  ASSERT_EQ(bell["foldable_areas"].size(), 2u);
  const double whole = signed_area(test::dumbbell(0.7));
  const double sum = bell["foldable_areas"][0]["area"].get<double>() + bell["foldable_areas"][1]["area"].get<double>();
  EXPECT_NEAR(sum, whole, 0.01 * whole);
}

TEST(WriteAnalysisJson, CountsTrianglesByClassBeforeAndAfterPruning) {
  const Flower flower = card_and_dumbbell();
  const auto j = nlohmann::ordered_json::parse(write_analysis_json(flower));
  for (std::size_t i = 0; i < flower.parts.size(); ++i) {
    const FoldAnalysis& a = flower.parts[i].analysis;
    const auto& c = j["components"][i];
    EXPECT_EQ(c["outline_points"].get<std::size_t>(), a.mesh.vertices.size());
    // Keys in DESIGN.md's order.
    EXPECT_NE(c.dump().find(R"("triangles":{"terminal":)"), std::string::npos);
    const auto sum = [](const nlohmann::ordered_json& k) {
      return k["terminal"].get<std::size_t>() + k["sleeve"].get<std::size_t>() + k["junction"].get<std::size_t>();
    };
    std::size_t kept = 0;
    for (char p : a.pruned) kept += p ? 0 : 1;
    EXPECT_EQ(sum(c["triangles"]), a.mesh.triangles.size());
    EXPECT_EQ(sum(c["pruned"]), kept);
    EXPECT_EQ(c["mesh"]["vertices"].get<std::size_t>(), flower.parts[i].mesh.positions.size());
    EXPECT_EQ(c["mesh"]["triangles"].get<std::size_t>(), flower.parts[i].mesh.triangles.size());
  }
  // A dumbbell has two terminal ends joined by sleeves.
  EXPECT_GE(j["components"][1]["pruned"]["terminal"].get<std::size_t>(), 2u);
  EXPECT_GT(j["components"][1]["pruned"]["sleeve"].get<std::size_t>(), 0u);
}

TEST(WriteAnalysisJson, RecordsEachFoldWithItsStretch) {
  const auto bell = nlohmann::json::parse(write_analysis_json(card_and_dumbbell()))["components"][1];
  ASSERT_EQ(bell["folds"].size(), 1u);
  const auto& fold = bell["folds"][0];
  EXPECT_EQ(fold["operation"], 0);
  EXPECT_EQ(fold["kind"], "fold");
  EXPECT_EQ(fold["angle"], 30.0);
  const int area = fold["area"];
  ASSERT_GE(area, 0);
  ASSERT_LT(area, 2);
  EXPECT_GE(fold["stretch"]["linear"].get<double>(), 0.0);
  EXPECT_GE(fold["stretch"]["isometric"].get<double>(), 0.0);
}

TEST(WriteAnalysisJson, RoundsToAMillionthAndNeverWritesMinusZero) {
  const std::string text = write_analysis_json(card_and_dumbbell());
  EXPECT_EQ(text.find("-0,"), std::string::npos);
  EXPECT_EQ(text.find("-0]"), std::string::npos);
  EXPECT_EQ(text.find("-0.0,"), std::string::npos);
  const auto j = nlohmann::json::parse(text);
  for (const auto& c : j["components"])
    for (const auto& axis : c["fold_axes"])
      for (const char* end : {"from", "to"})
        for (const auto& v : axis[end]) {
          const double x = v.get<double>();
          EXPECT_NEAR(x * 1e6, std::round(x * 1e6), 1e-3) << x;
        }
  EXPECT_EQ(text.back(), '\n');
}

TEST(WriteAnalysisJson, GivesTheSameBytesEveryTime) {
  EXPECT_EQ(write_analysis_json(card_and_dumbbell()), write_analysis_json(card_and_dumbbell()));
}

TEST(WriteAnalysisSvg, IsWellFormed) {
  EXPECT_TRUE(well_formed_xml(write_analysis_svg(card_and_dumbbell())));
  EXPECT_TRUE(well_formed_xml(write_analysis_svg(card_and_dumbbell("a & <b> \"c\""))));
}

TEST(WriteAnalysisSvg, EscapesTheNameInItsTitle) {
  const std::string svg = write_analysis_svg(card_and_dumbbell("a & <b>"));
  EXPECT_NE(svg.find("<title>a &amp; &lt;b&gt;: fold analysis</title>"), std::string::npos);
}

TEST(WriteAnalysisSvg, DrawsAndNumbersEveryAxisWithYUp) {
  const Flower flower = card_and_dumbbell();
  const std::string svg = write_analysis_svg(flower);
  std::size_t axes = 0;
  for (const Part& part : flower.parts) {
    EXPECT_NE(svg.find("<g id=\"" + part.id + "\">"), std::string::npos) << part.id;
    for (const FoldAxis& axis : part.analysis.axes) {
      // Canvas y runs up, SVG's down.
      const std::string line = "<line x1=\"" + svg_number(axis.from.x) + "\" y1=\"" + svg_number(-axis.from.y) +
                               "\" x2=\"" + svg_number(axis.to.x) + "\" y2=\"" + svg_number(-axis.to.y) + "\"";
      EXPECT_NE(svg.find(line), std::string::npos) << line;
      ++axes;
    }
  }
  EXPECT_EQ(axes, 2u);
  EXPECT_EQ(count(svg, "<line "), axes);
  EXPECT_EQ(count(svg, "paint-order=\"stroke\" text-anchor=\"middle\">0</text>"), 2u);  // each part's axis 0
}

TEST(WriteAnalysisSvg, DrawsEveryTriangleAndFadesThePrunedOnes) {
  const Flower flower = card_and_dumbbell();
  const std::string svg = write_analysis_svg(flower);
  std::size_t triangles = 0, pruned = 0;
  for (const Part& part : flower.parts) {
    triangles += part.analysis.mesh.triangles.size();
    for (char p : part.analysis.pruned) pruned += p ? 1 : 0;
  }
  EXPECT_EQ(count(svg, "fill-opacity=\"0.85\""), triangles - pruned);
  EXPECT_EQ(count(svg, "fill-opacity=\"0.22\""), pruned);
  EXPECT_GT(pruned, 0u);  // the dumbbell's discs lose their small terminal fans
}

}  // namespace
}  // namespace orchid

namespace orchid {
namespace {

// A square creased straight across its foot and along a bent line across its top.
Flower creased_square() {
  const std::string text = R"({"format": "orchid/1", "components": [{"id": "q", "kind": "cutout", "detail": 1,
    "outline": [[0, 0], [10, 0], [10, 10], [0, 10]]}], "operations": [
    {"crease": {"component": "q", "line": [[-1, 2], [11, 2]], "side": [5, 1], "angle": 20}},
    {"crease": {"component": "q", "line": [[-2, 5], [5, 8], [12, 5]], "side": [5, 9], "angle": 30}}]})";
  return built(text);
}

TEST(WriteAnalysisJson, GivesACurvedCreaseItsLineAndAStraightOneNone) {
  const Flower flower = creased_square();
  const auto axes = nlohmann::json::parse(write_analysis_json(flower))["components"][0]["fold_axes"];
  const std::size_t first = flower.parts[0].analysis.axes.size();  // the creases' axes follow
  ASSERT_EQ(axes.size(), first + 2);
  EXPECT_FALSE(axes[first].contains("line"));
  const auto& curved = axes[first + 1];
  EXPECT_EQ(curved["kind"], "crease");
  ASSERT_TRUE(curved.contains("line"));
  ASSERT_EQ(curved["line"].size(), 3u);
  EXPECT_EQ(curved["line"][0], curved["from"]);
  EXPECT_EQ(curved["line"][1], nlohmann::json::parse("[5.0, 8.0]"));
  EXPECT_EQ(curved["line"][2], curved["to"]);
}

TEST(WriteAnalysisSvg, DrawsACurvedCreaseAlongItsPolyline) {
  const Flower flower = creased_square();
  const std::string svg = write_analysis_svg(flower);
  EXPECT_TRUE(well_formed_xml(svg));
  EXPECT_EQ(count(svg, "<polyline "), 1u);
  EXPECT_NE(svg.find("<polyline points=\"0.000,-5.857 5.000,-8.000 10.000,-5.857\""), std::string::npos) << svg;
  EXPECT_EQ(count(svg, "<line "), flower.parts[0].analysis.axes.size() + 1);  // the straight ones
}

}  // namespace
}  // namespace orchid

#include "document/read_svg.h"

#include <gtest/gtest.h>

#include <chrono>
#include <cmath>
#include <string>
#include <variant>

#include "document/read_document.h"
#include "document/svg_units.h"

namespace orchid {
namespace {

const char* const kRoot =
    R"(<svg xmlns="http://www.w3.org/2000/svg" xmlns:inkscape="http://www.inkscape.org/namespaces/inkscape" )";

// `body` inside a root of 100 x 100 mm over a viewBox of 100 x 100 (one user unit a mm).
std::string mm_drawing(const std::string& body) {
  return std::string(kRoot) + "width=\"100mm\" height=\"100mm\" viewBox=\"0 0 100 100\">\n" + body + "\n</svg>\n";
}

std::optional<Document> read(const std::string& svg, Problems& problems) {
  auto doc = read_document(SourceFile("d.svg", svg), problems);
  for (const Problem& p : problems.list()) std::printf("%s\n", format_problem(p).c_str());
  return doc;
}

Document good(const std::string& svg) {
  Problems problems;
  auto doc = read(svg, problems);
  EXPECT_TRUE(doc && problems.empty());
  return doc ? std::move(*doc) : Document{};
}

Problem only(const std::string& svg) {
  Problems problems;
  EXPECT_FALSE(read(svg, problems).has_value());
  EXPECT_EQ(problems.size(), 1u);
  return problems.empty() ? Problem{} : problems.list()[0];
}

bool says(const Problem& p, const std::string& text) { return p.message.find(text) != std::string::npos; }

const Component& named(const Document& doc, const std::string& id) {
  for (const Component& c : doc.components)
    if (c.id == id) return c;
  ADD_FAILURE() << "no component " << id;
  static const Component none;
  return none;
}

// --- units and the canvas ---

TEST(ReadSvg, MapsUserUnitsByWidthOverViewBoxWithYUp) {
  const Document doc = good(std::string(kRoot) +
                            R"(width="200mm" height="200mm" viewBox="0 0 100 100"><polygon id="t" points="10,10 20,10 20,30"/></svg>)");
  EXPECT_EQ(doc.units, Units::Millimetres);
  const Stroke& s = named(doc, "t").outline;
  ASSERT_EQ(s.points.size(), 3u);
  EXPECT_EQ(s.points[0], (Vec2{20, -20}));
  EXPECT_EQ(s.points[2], (Vec2{40, -60}));
  EXPECT_EQ(doc.head, (Vec2{100, -100}));  // the viewBox's centre
}

TEST(ReadSvg, TakesTheUnitsOfTheWidthOrOfDataOrchidUnits) {
  auto scale = [](const std::string& attributes, Units want) {
    const Document doc = good(std::string(kRoot) + attributes + R"(><polygon id="t" points="0,0 10,0 10,10"/></svg>)");
    EXPECT_EQ(doc.units, want) << attributes;
    return named(doc, "t").outline.points[1].x / 10;
  };
  EXPECT_NEAR(scale(R"(width="2in" height="2in" viewBox="0 0 100 100")", Units::Millimetres), 50.8 / 100, 1e-12);
  EXPECT_NEAR(scale(R"(width="10cm" height="10cm" viewBox="0 0 100 100")", Units::Centimetres), 0.1, 1e-12);
  EXPECT_NEAR(scale(R"(width="400" height="400" viewBox="0 0 100 100")", Units::Pixels), 4, 1e-12);
  EXPECT_NEAR(scale(R"(width="72pt" height="72pt" viewBox="0 0 100 100")", Units::Millimetres), 0.254, 1e-12);
  EXPECT_NEAR(scale(R"(width="100mm" height="100mm" viewBox="0 0 100 100" data-orchid-units="cm")",
                    Units::Centimetres), 0.1, 1e-12);
  // No viewBox: a user unit is a px, whatever the width's unit.
  EXPECT_NEAR(scale(R"(width="100mm" height="100mm")", Units::Millimetres), 25.4 / 96, 1e-12);
  EXPECT_NEAR(scale("", Units::Pixels), 1, 1e-12);
}

TEST(ReadSvg, PreserveAspectRatioMeetSliceAndNone) {
  auto scales = [](const std::string& par) {
    const Document doc = good(std::string(kRoot) + R"(width="200mm" height="100mm" viewBox="0 0 100 100" )" + par +
                              R"(><polygon id="t" points="0,0 10,0 10,10"/></svg>)");
    const Stroke& s = named(doc, "t").outline;
    return Vec2{s.points[1].x / 10, -s.points[2].y / 10};
  };
  EXPECT_EQ(scales(""), (Vec2{1, 1}));  // xMidYMid meet: the smaller, uniform
  EXPECT_EQ(scales(R"(preserveAspectRatio="xMinYMax slice")"), (Vec2{2, 2}));
  EXPECT_EQ(scales(R"(preserveAspectRatio="none")"), (Vec2{2, 1}));
  const Problem p = only(std::string(kRoot) + R"(viewBox="0 0 1 1" preserveAspectRatio="xMidYMiddle"><circle r="1"/></svg>)");
  EXPECT_TRUE(says(p, "preserveAspectRatio must be")) << p.message;
}

TEST(ReadSvg, TheHeadComesFromDataOrchidHeadInCanvasUnits) {
  const Document doc = good(mm_drawing(R"(<circle id="c" r="5"/>)").replace(std::string(kRoot).size(), 0,
                                                                               R"(data-orchid-head="3 -4" )"));
  EXPECT_EQ(doc.head, (Vec2{3, -4}));
}

TEST(ReadSvg, RefusesAZeroViewBoxAtTheAttribute) {
  const Problem p = only("<svg width=\"10mm\"\n     viewBox=\"0 0 0 10\"><circle r=\"1\"/></svg>");
  EXPECT_EQ(p.file, "d.svg");
  EXPECT_EQ(p.line, 2u);
  EXPECT_EQ(p.column, 15u);
  EXPECT_TRUE(says(p, "viewBox's width and height must be positive")) << p.message;
}

TEST(ReadSvg, RefusesNonFiniteNumbersWhereverTheyAre) {
  EXPECT_TRUE(says(only(R"(<svg width="1e999mm"><circle r="1"/></svg>)"), "1e999"));
  EXPECT_TRUE(says(only(R"(<svg viewBox="0 0 NaN 10"><circle r="1"/></svg>)"), "viewBox"));
  EXPECT_TRUE(says(only(mm_drawing(R"(<polygon points="0,0 1e999,0 1,1"/>)")), "points"));
  const Problem t = only(mm_drawing(R"(<path transform='translate(1e999)' d="M0 0 L1 0 L1 1Z"/>)"));
  EXPECT_EQ(t.line, 2u);
  EXPECT_EQ(t.column, 28u);  // the number in the transform
  const Problem far = only(mm_drawing(R"(<path transform='scale(1e300)' d="M0 0 L1 0 L1 1Z"/>)"));
  EXPECT_TRUE(says(far, "too far from the origin") || says(far, "too large")) << far.message;
}

// --- shapes and transforms ---

TEST(ReadSvg, RectWithRoundedCornersStaysInsideItsBox) {
  const Document doc = good(mm_drawing(R"(<rect id="r" x="10" y="10" width="40" height="20" rx="5"/>)"));
  const Component& c = named(doc, "r");
  ASSERT_GT(c.outline.points.size(), 8u);  // corners flattened, not a plain box
  bool corner_cut = true;
  for (const Vec2& p : c.outline.points) {
    EXPECT_GE(p.x, 10 - 1e-9);
    EXPECT_LE(p.x, 50 + 1e-9);
    EXPECT_GE(p.y, -30 - 1e-9);
    EXPECT_LE(p.y, -10 + 1e-9);
    if (std::hypot(p.x - 10, p.y + 10) < 1) corner_cut = false;
  }
  EXPECT_TRUE(corner_cut);  // no point near the square corner (10, -10)
  const Document box = good(mm_drawing(R"(<rect id="r" width="4" height="2"/>)"));
  EXPECT_EQ(named(box, "r").outline.points.size(), 4u);
}

TEST(ReadSvg, CirclesAndEllipsesAreFlattenedWithinTheTolerance) {
  const Document doc = good(mm_drawing(R"(<circle id="c" cx="50" cy="50" r="10"/>
                                          <ellipse id="e" cx="0" cy="0" rx="20" ry="5"/>)"));
  const Stroke& c = named(doc, "c").outline;
  ASSERT_GT(c.points.size(), 20u);
  for (const Vec2& p : c.points) EXPECT_NEAR(std::hypot(p.x - 50, p.y + 50), 10, 1e-9);
  for (std::size_t i = 0; i < c.points.size(); ++i) {  // every chord's middle within the tolerance of the curve
    const Vec2 m = (c.points[i] + c.points[(i + 1) % c.points.size()]) * 0.5;
    EXPECT_GT(std::hypot(m.x - 50, m.y + 50), 10 - kSvgFlatteningMm - 1e-9);
  }
  for (const Vec2& p : named(doc, "e").outline.points)
    EXPECT_NEAR(p.x * p.x / 400 + p.y * p.y / 25, 1, 1e-9);
}

TEST(ReadSvg, PolygonPolylineAndLineAreTheirPoints) {
  const Document doc = good(mm_drawing(R"(<polygon id="g" points="0,0 10,0 10,10 0,0"/>
    <g data-orchid-kind="petal" id="p">
      <line data-orchid-stroke="axis" x1="0" y1="0" x2="0" y2="10"/>
      <polyline data-orchid-stroke="left" points="0 0 -3 5 0 10"/>
      <polyline data-orchid-stroke="right" points="0 0 3 5 0 10"/>
    </g>)"));
  EXPECT_EQ(named(doc, "g").outline.points.size(), 3u);  // ending where it began is closed, the point not repeated
  const Component& p = named(doc, "p");
  EXPECT_EQ(p.surface, SurfaceKind::ThreeStroke);
  EXPECT_EQ(p.axis.points.size(), 2u);
  EXPECT_EQ(p.left.points[1], (Vec2{-3, -5}));
  EXPECT_EQ(p.right.points.size(), 3u);
}

TEST(ReadSvg, NestedTransformsComposeParentThenChild) {
  const Document doc = good(mm_drawing(R"(<g transform='translate(10 0)'><g transform='rotate(90)'>
      <polygon id="t" transform='scale(2)' points="1,0 2,0 2,1"/></g></g>)"));
  // (1, 0) scaled to (2, 0), turned to (0, 2), moved to (10, 2); y flipped.
  const Vec2 p = named(doc, "t").outline.points[0];
  EXPECT_NEAR(p.x, 10, 1e-12);
  EXPECT_NEAR(p.y, -2, 1e-12);
}

// Review finding 10: a <switch>'s children were dropped without a word.
TEST(ReadSvg, ASwitchDrawsItsFirstChildThatApplies) {
  const Document one = good(mm_drawing(R"svg(<switch transform="translate(1 0)"><circle id="c" cx="10" cy="10" r="5"/>
      <circle id="d" r="1"/></switch>)svg"));
  ASSERT_EQ(one.components.size(), 1u);
  EXPECT_EQ(one.components[0].id, "c");
  double right = -1e9;
  for (Vec2 p : one.components[0].outline.points) right = std::max(right, p.x);
  EXPECT_NEAR(right, 16, 1e-9);  // the switch's transform applies
  // Illustrator's: an extension's foreignObject first, then the drawing; a language variant.
  const Document ai = good(mm_drawing(R"(<switch><foreignObject requiredExtensions="http://ns.adobe.com/AI/10.0/"/>
      <circle id="fr" systemLanguage="fr" r="1"/><g id="g" systemLanguage="de, en-GB" data-orchid-kind="petal">
      <circle r="2"/></g><circle id="last" r="3"/></switch>)"));
  ASSERT_EQ(ai.components.size(), 1u);
  EXPECT_EQ(ai.components[0].id, "g");
}

TEST(ReadSvg, SkipsWhatIsHiddenEvenWhenAGroupOrLayerHidesIt) {
  const Document doc = good(mm_drawing(R"(
    <g style="display:none"><g><circle id="hidden1" r="3"/></g></g>
    <g inkscape:groupmode="layer" display="none"><circle id="hidden2" r="3"/></g>
    <circle id="hidden3" r="3" style="fill:red;visibility:hidden"/>
    <g visibility="hidden"><circle id="shown" r="3" visibility="visible"/></g>
    <defs><circle id="def" r="3"/></defs><title>t</title><text>words</text>)"));
  ASSERT_EQ(doc.components.size(), 1u);
  EXPECT_EQ(doc.components[0].id, "shown");
}

// --- the mapping ---

TEST(ReadSvg, LayersGiveKindsAndOnionSkinLayers) {
  const Document doc = good(mm_drawing(R"(
    <g inkscape:groupmode="layer" inkscape:label="Sepals">
      <path id="dorsal" d="M0 0 L5 0 L5 5 Z"/>
    </g>
    <g inkscape:groupmode="layer" inkscape:label="petals">
      <g id="left-petal"><circle r="4"/></g>
      <g id="front" data-orchid-layer="9"><circle r="4"/></g>
    </g>
    <g inkscape:groupmode="layer" inkscape:label="sketch" data-orchid-layer="5"><circle id="loose" r="1"/></g>
    <rect id="box" width="3" height="3"/>)"));
  ASSERT_EQ(doc.components.size(), 5u);
  EXPECT_EQ(named(doc, "dorsal").kind, ComponentKind::Sepal);
  EXPECT_EQ(named(doc, "dorsal").layer, 0);
  EXPECT_EQ(named(doc, "left-petal").kind, ComponentKind::Petal);
  EXPECT_EQ(named(doc, "left-petal").layer, 1);  // the second layer
  EXPECT_EQ(named(doc, "front").layer, 9);
  EXPECT_EQ(named(doc, "loose").kind, ComponentKind::Cutout);
  EXPECT_EQ(named(doc, "loose").layer, 5);
  EXPECT_EQ(named(doc, "box").layer, default_layer(ComponentKind::Cutout));
}

TEST(ReadSvg, AnInkscapePrefixOfAnotherNameStillMarksLayers) {
  const Document doc = good(R"(<svg xmlns="http://www.w3.org/2000/svg" xmlns:ink="http://www.inkscape.org/namespaces/inkscape">
    <g ink:groupmode="layer" ink:label="column"><g id="col"><circle r="2"/></g></g></svg>)");
  EXPECT_EQ(named(doc, "col").kind, ComponentKind::Column);
}

TEST(ReadSvg, GivesComponentsWithoutAnIdAStableOne) {
  const Document doc = good(mm_drawing(R"(<circle r="1"/><circle id="cutout-1" cx="5" r="1"/>
    <g data-orchid-kind="column"><circle r="1"/></g>)"));
  ASSERT_EQ(doc.components.size(), 3u);
  EXPECT_EQ(doc.components[0].id, "cutout-2");  // cutout-1 is taken
  EXPECT_EQ(doc.components[2].id, "column-1");
}

TEST(ReadSvg, DataOrchidAttributesCarryWhatJsonComponentsCarry) {
  const Document doc = good(mm_drawing(R"(<g id="lip" data-orchid-kind="labellum" data-orchid-ripple-height="1.5"
      data-orchid-ripple-count="8" data-orchid-depth="0.5" data-orchid-color="#ff8000" data-orchid-snap="false"
      data-orchid-detail="0.25" data-orchid-layer="7">
      <path data-orchid-stroke="profile" d="M -8 3 L -8 12 L 0 20 L 8 12 L 8 3"/></g>)"));
  const Component& c = named(doc, "lip");
  EXPECT_EQ(c.surface, SurfaceKind::Profile);
  EXPECT_EQ(c.ripple_height, 1.5);
  EXPECT_EQ(c.ripple_count, 8);
  EXPECT_EQ(c.depth, 0.5);
  EXPECT_TRUE(c.material.color_given);
  EXPECT_NEAR(c.material.color.g, 0.2158605, 1e-6);
  EXPECT_FALSE(c.snap);
  EXPECT_EQ(*c.detail, 0.25);
  EXPECT_EQ(c.layer, 7);
}

TEST(ReadSvg, RefusesDataOrchidValuesByTheJsonRules) {
  EXPECT_TRUE(says(only(mm_drawing(R"(<circle r="1" data-orchid-detail="-1"/>)")),
                   "data-orchid-detail must be a positive spacing"));
  EXPECT_TRUE(says(only(mm_drawing(R"(<circle r="1" data-orchid-layer="16"/>)")), "whole number from 0 (back) to 15"));
  EXPECT_TRUE(says(only(mm_drawing(R"(<circle r="1" data-orchid-color="red"/>)")), "\"#rrggbb\""));
  EXPECT_TRUE(says(only(mm_drawing(R"(<circle r="1" id="bad id"/>)")), "letters, digits"));
  EXPECT_TRUE(says(only(mm_drawing(R"(<circle r="1" data-orchid-depth="1"/>)")), "goes with a labellum's profile"));
}

TEST(ReadSvg, RefusesUnknownDataOrchidAttributesAtTheirName) {
  const Problem p = only(mm_drawing(R"(<circle r="1" data-orchid-sanp="false"/>)"));
  EXPECT_EQ(p.line, 2u);
  EXPECT_EQ(p.column, 15u);
  EXPECT_TRUE(says(p, "did you mean 'data-orchid-snap'")) << p.message;
  EXPECT_TRUE(says(only(mm_drawing(R"(<g><circle r="1" data-orchid-stroke="outline"/></g><g data-orchid-detail="1"/>)")),
                   "goes on a component"));
}

// --- errors with their place ---

TEST(ReadSvg, PlacesMalformedXmlAtItsLineAndColumn) {
  const Problem p = only("<svg>\n  <g>\n</svg>");
  EXPECT_EQ(p.line, 3u);
  EXPECT_EQ(p.column, 3u);
  EXPECT_TRUE(says(p, "malformed XML: Start-end tags mismatch")) << p.message;
  EXPECT_TRUE(says(only("<html/>"), "not 'svg'"));
}

TEST(ReadSvg, PlacesABadPathAtTheOffendingCommand) {
  const Problem p = only(mm_drawing("<path id=\"p\"\n      d=\"M 0 0 L 10 0\n         K 3 3 Z\"/>"));
  EXPECT_EQ(p.line, 4u);
  EXPECT_EQ(p.column, 10u);  // the K
  EXPECT_EQ(p.component, "p");
  // An attribute in single quotes, after one whose value holds the other quote.
  const Problem q = only(mm_drawing(R"(<path title='say "d"' d='M 0 0 L 1e999 0'/>)"));
  EXPECT_EQ(q.line, 2u);
  EXPECT_EQ(q.column, 34u);  // the number
  EXPECT_TRUE(says(q, "1e999")) << q.message;
}

TEST(ReadSvg, NamesTheStrokesOfAGroupWithNoRoles) {
  const Problem two = only(mm_drawing(R"(<g id="g" data-orchid-kind="petal"><circle id="a" r="1"/>
      <circle id="b" r="2"/></g>)"));
  EXPECT_EQ(two.line, 3u);
  EXPECT_TRUE(says(two, "more than one stroke has no role: 'a' and 'b'")) << two.message;
  const Problem open = only(mm_drawing(R"(<g id="g" data-orchid-kind="petal"><path id="o" d="M0 0 L 1 1"/></g>)"));
  EXPECT_TRUE(says(open, "the open stroke 'o' has no role")) << open.message;
  EXPECT_TRUE(says(only(mm_drawing(R"(<path id="loose" d="M0 0 L 1 1"/>)")), "the open stroke 'loose'"));
}

// Review finding 9: the subpaths of a compound path (Path > Combine) share one element.
TEST(ReadSvg, NamesTheSubpathsOfACompoundPath) {
  const Problem lone = only(mm_drawing(R"(<path d="M 0 0 l 10 0 z l 0 10 l -10 0 z"/>)"));
  EXPECT_TRUE(says(lone, "more than one stroke has no role: subpaths 1 and 2 of the <path> at line 2, a compound "
                         "path that Inkscape's Path > Break Apart splits (give each")) << lone.message;
  const Problem axis = only(mm_drawing(R"(<g id="p" data-orchid-kind="petal">
      <path data-orchid-stroke="axis" d="M0 0 L0 9 M 1 0 L 1 9"/><path data-orchid-stroke="left" d="M0 0 L-3 5 L0 9"/>
      <path data-orchid-stroke="right" d="M0 0 L3 5 L0 9"/></g>)"));
  EXPECT_TRUE(says(axis, "two strokes are the axis: subpaths 1 and 2 of the <path> at line 3, a compound path"))
      << axis.message;
  const Problem three = only(mm_drawing(R"(<g id="g" data-orchid-kind="petal"><path id="c" d="M0 0 L 1 1 M 2 2 L 3 3 M 4 4 L 5 5"/></g>)"));
  EXPECT_TRUE(says(three, "subpaths 1 and 2 of 'c'")) << three.message;
}

// Review findings 4 and 8: a shape's own attributes are named, not the path data it
// stands for, and a radius that is not a number is one error, not also "negative".
TEST(ReadSvg, NamesTheShapesAttributesWhenTheyOverflowOrAreNotNumbers) {
  const Problem rect = only(mm_drawing(R"(<rect x="1e308" y="0" width="1e308" height="10"/>)"));
  EXPECT_EQ(rect.message, "x + width is past the largest number (1e+308 and 1e+308)");
  EXPECT_EQ(rect.column, 2u);
  EXPECT_EQ(only(mm_drawing(R"(<circle cx="1" cy="-1e308" r="1e308"/>)")).message,
            "cy + r is past the largest number (-1e+308 and 1e+308)");
  EXPECT_EQ(only(mm_drawing(R"(<ellipse cx="1e308" rx="1e308" ry="1"/>)")).message,
            "cx + rx is past the largest number (1e+308 and 1e+308)");
  const Problem nan = only(mm_drawing(R"(<rect width="10" height="10" rx="nan"/>)"));
  EXPECT_TRUE(says(nan, "in 'rx': expected a number")) << nan.message;
  EXPECT_EQ(only(mm_drawing(R"(<rect width="10" height="-1"/>)")).message, "in 'height': a negative size");
  EXPECT_EQ(only(mm_drawing(R"(<circle r="10%"/>)")).message, "in 'r': percentages, em and ex have no size here");
}

TEST(ReadSvg, RefusesTwoOutlinesAndAThreeStrokePartMissingARole) {
  const Problem two = only(mm_drawing(R"(<g id="g" data-orchid-kind="cutout">
      <circle id="a" r="1" data-orchid-stroke="outline"/><circle id="b" r="2"/></g>)"));
  EXPECT_TRUE(says(two, "two outlines in one component: 'a' and 'b'")) << two.message;
  const Problem missing = only(mm_drawing(R"(<g id="p" data-orchid-kind="petal">
      <path data-orchid-stroke="axis" d="M0 0 L0 9"/><path data-orchid-stroke="left" d="M0 0 L-3 5 L0 9"/></g>)"));
  EXPECT_EQ(missing.line, 2u);
  EXPECT_TRUE(says(missing, "needs a stroke with data-orchid-stroke=\"right\" too")) << missing.message;
  EXPECT_TRUE(says(only(mm_drawing(R"(<g data-orchid-kind="column"><path data-orchid-stroke="axis" d="M0 0 L0 9"/>
      <path data-orchid-stroke="left" d="M0 0 L0 9"/><path data-orchid-stroke="right" d="M0 0 L0 9"/></g>)")),
                   "make sepals and petals, not a column"));
}

TEST(ReadSvg, JoinsAnOutlineDrawnInSeveralOpenPaths) {
  const Document doc = good(mm_drawing(R"(<g id="leaf" data-orchid-kind="petal">
      <path data-orchid-stroke="outline" d="M 0 0 C 5 -5 15 -5 20 0"/>
      <path data-orchid-stroke="outline" d="M 20.1 0 C 15 5 5 5 0 0.1"/></g>)"));
  const Component& c = named(doc, "leaf");
  EXPECT_EQ(c.surface, SurfaceKind::Cutout);
  EXPECT_GT(c.outline.points.size(), 10u);
  const Problem apart = only(mm_drawing(R"(<g id="leaf" data-orchid-kind="petal">
      <path data-orchid-stroke="outline" d="M 0 0 L 20 0"/>
      <path data-orchid-stroke="outline" d="M 20 10 L 0 10"/></g>)"));
  EXPECT_EQ(apart.component, "leaf");
  EXPECT_GE(apart.line, 3u);
}

TEST(ReadSvg, RefusesUnknownKindsRolesAndUse) {
  EXPECT_TRUE(says(only(mm_drawing(R"(<g data-orchid-kind="leaf"><circle r="1"/></g>)")), "unknown kind \"leaf\""));
  EXPECT_TRUE(says(only(mm_drawing(R"(<g data-orchid-kind="petal"><circle r="1" data-orchid-stroke="edge"/></g>)")),
                   "unknown stroke role \"edge\""));
  EXPECT_TRUE(says(only(mm_drawing(R"(<circle id="c" r="1"/><use href="#c" x="5"/>)")), "<use> is not supported"));
  EXPECT_TRUE(says(only(mm_drawing(R"(<circle id="c" r="1"/><svg><circle r="1"/></svg>)")), "nested <svg>"));
  EXPECT_TRUE(says(only(mm_drawing(R"(<g data-orchid-kind="petal"><g data-orchid-kind="sepal"/></g>)")),
                   "a component inside the component"));
}

// --- operations in <metadata> ---

TEST(ReadSvg, ReadsOperationsFromMetadataTextOrAChildElement) {
  const std::string ops = R"({"format": "orchid-ops/1", "operations": [{"rotate": {"component": "c", "yaw": 10}}]})";
  for (const std::string& metadata :
       {"<metadata><![CDATA[" + ops + "]]></metadata>", "<metadata>\n  " + ops + "\n</metadata>",
        "<metadata><rdf:RDF xmlns:rdf=\"http://www.w3.org/1999/02/22-rdf-syntax-ns#\"/>"
        "<orchid:ops xmlns:orchid=\"https://orchidc.invalid/ns\">" + ops + "</orchid:ops></metadata>"}) {
    const Document doc = good(mm_drawing("<circle id=\"c\" r=\"1\"/>" + metadata));
    ASSERT_EQ(doc.operations.size(), 1u) << metadata;
    EXPECT_EQ(doc.operations[0].component, "c");
    EXPECT_TRUE(std::holds_alternative<RotateOp>(doc.operations[0].action));
  }
}

TEST(ReadSvg, PlacesAProblemOfTheMetadataOperationsInTheSvgFile) {
  const Problem p = only(mm_drawing("<circle id=\"c\" r=\"1\"/>\n<metadata><![CDATA[{\"format\": \"orchid-ops/1\",\n"
                                    "  \"operations\": [{\"rotate\": {\"component\": \"c\", \"yaw\": \"x\"}}]}]]>"
                                    "</metadata>"));
  EXPECT_EQ(p.file, "d.svg");
  EXPECT_EQ(p.line, 4u);
  EXPECT_EQ(p.column, 55u);  // the "x"
}

TEST(ReadSvg, ReadsMetadataOperationsWrittenWithReferencesAsInkscapeSavesText) {
  const std::string ops = "{&quot;format&quot;: &quot;orchid-ops/1&quot;, &quot;operations&quot;:\n"
                          "  [{&quot;rotate&quot;: {&quot;component&quot;: &quot;c&quot;, &quot;yaw&quot;: 5}}]}";
  const Document doc = good(mm_drawing("<circle id=\"c\" r=\"1\"/><metadata>" + ops + "</metadata>"));
  ASSERT_EQ(doc.operations.size(), 1u);
  EXPECT_EQ(doc.operations[0].component, "c");
  const std::string bad = mm_drawing("<circle id=\"c\" r=\"1\"/>\n<metadata>{&quot;format&quot;: &quot;orchid-ops/1&quot;, "
                                     "&quot;operations&quot;: [{&quot;rotate&quot;: {&quot;component&quot;: "
                                     "&quot;c&quot;, &quot;yaw&quot;: &quot;x&quot;}}]}</metadata>");
  const Problem p = only(bad);
  EXPECT_EQ(p.line, 3u);
  // The string "x" is placed at the '&' of the &quot; that opens it.
  const std::size_t quote = bad.find("&quot;x&quot;");
  EXPECT_EQ(p.column, quote - bad.rfind('\n', quote));
  EXPECT_TRUE(says(p, "\"yaw\" must be a number")) << p.message;
}

TEST(ReadSvg, ReadsModifiersAsJsonInAnAttribute) {
  const std::string petal = R"(<g id="p" data-orchid-kind="petal"
      data-orchid-modifiers='[{"across": 0.5, "curve": [[-1, 2], [0, 0], [1, 2]]}, {"along": [[0, 0], [1, X]]}]'>
      <path data-orchid-stroke="axis" d="M0 0 L0 9"/><path data-orchid-stroke="left" d="M0 0 L-3 5 L0 9"/>
      <path data-orchid-stroke="right" d="M0 0 L3 5 L0 9"/></g>)";
  std::string fixed = petal;
  fixed.replace(fixed.find('X'), 1, "1");
  const Document doc = good(mm_drawing(fixed));
  const Component& c = doc.components.at(0);
  ASSERT_EQ(c.modifiers.size(), 2u);
  EXPECT_EQ(c.modifiers[0].at, 0.5);
  EXPECT_EQ(c.modifiers[1].kind, Modifier::Kind::Along);
  const Problem p = only(mm_drawing(petal));
  EXPECT_EQ(p.line, 3u);
  EXPECT_EQ(p.column, 107u);  // the X, a JSON syntax error placed in the SVG
  EXPECT_EQ(p.component, "p");  // named like the reader's own problems (review finding 5)
  EXPECT_TRUE(says(only(mm_drawing(R"(<circle r="1" data-orchid-modifiers='[{"along": [[0, 0], [1, 1]]}]'/>)")),
                   "\"modifiers\" warp three-stroke parts only"));
}

// Review finding 10: the modifiers were read with the default limits, not the reader's.
TEST(ReadSvg, ReadsModifiersWithinTheReadersLimits) {
  const std::string petal = mm_drawing(R"(<g id="p" data-orchid-kind="petal"
      data-orchid-modifiers='[{"along": [[0, 0], [0.3, 1], [0.6, 1], [1, 0]]}]'>
      <path data-orchid-stroke="axis" d="M0 0 L0 9"/><path data-orchid-stroke="left" d="M0 0 L-3 5 L0 9"/>
      <path data-orchid-stroke="right" d="M0 0 L3 5 L0 9"/></g>)");
  good(petal);
  ReadLimits limits;
  limits.max_stroke_points = 3;
  Problems problems;
  EXPECT_FALSE(read_document(SourceFile("d.svg", petal), problems, limits));
  ASSERT_EQ(problems.size(), 1u);
  EXPECT_EQ(problems.list()[0].message, "\"along\" has 4 points, more than the limit of 3");
}

// --- hostile input ---

// Review finding 2: pugixml does not check these well-formedness constraints of XML 1.0,
// and libxml2 (so Inkscape) refuses each.
TEST(ReadSvg, RefusesARepeatedAttributeAtItsSecondName) {
  const std::string svg = mm_drawing(R"(<path d="M0 0 L 10 0 L 10 10 Z" d="M 1 1"/>)");
  const Problem p = only(svg);
  EXPECT_EQ(p.line, 2u);
  EXPECT_EQ(p.column, svg.find("d=\"M 1") - svg.find('\n'));
  EXPECT_EQ(p.message, "malformed XML: the attribute 'd' is given twice in one tag");
  std::string many = "<g";  // found in linear time among many
  for (int i = 0; i < 100000; ++i) many += " a" + std::to_string(i) + "=\"1\"";
  EXPECT_TRUE(says(only(mm_drawing(many + " a99999=\"2\"/>")), "'a99999' is given twice"));
}

TEST(ReadSvg, RefusesAnElementOrTextAfterTheRoot) {
  const std::string svg = mm_drawing("<circle id=\"c\" r=\"1\"/>") + "<extra/>\n";
  const Problem p = only(svg);
  EXPECT_EQ(p.line, 4u);
  EXPECT_TRUE(says(p, "malformed XML: an element after the root element's end")) << p.message;
  EXPECT_TRUE(says(only(mm_drawing("<circle id=\"c\" r=\"1\"/>") + "words\n"), "malformed XML: text after the root"));
  good(mm_drawing("<circle id=\"c\" r=\"1\"/>") + "<!-- a comment --><?pi x?>\n");  // Misc is allowed
}

TEST(ReadSvg, RefusesANulByteWithItsPlace) {
  const std::string svg = mm_drawing("<circle id=\"c\" r=\"1\"/>") + std::string(1, '\0');
  const Problem p = only(svg);
  EXPECT_EQ(p.line, 4u);
  EXPECT_EQ(p.column, 1u);
  EXPECT_EQ(p.message, "malformed XML: a NUL byte (character 0, which XML does not allow)");
}

TEST(ReadSvg, EntitiesStayInertBillionLaughsAndExternalFiles) {
  std::string laughs = "<?xml version=\"1.0\"?>\n<!DOCTYPE svg [\n<!ENTITY lol \"lol\">\n";
  for (int i = 1; i < 10; ++i)
    laughs += "<!ENTITY lol" + std::to_string(i) + " \"" + std::string(10, '&') + "\">\n";
  laughs += "<!ENTITY xxe SYSTEM \"file:///etc/passwd\">\n]>\n";
  const auto start = std::chrono::steady_clock::now();
  // In a text the references are kept as written and never expanded; a title draws nothing.
  const Document doc = good(laughs + mm_drawing("<title>&lol9;&xxe;</title><circle id=\"c\" r=\"1\"/>"));
  EXPECT_EQ(doc.components.size(), 1u);
  // In an attribute the reference is its own text, which is not a number.
  const Problem p = only(laughs + mm_drawing("<circle id=\"c\" r=\"&lol9;\"/>"));
  EXPECT_TRUE(says(p, "in 'r'")) << p.message;
  EXPECT_EQ(p.message.find("root:"), std::string::npos);
  EXPECT_LT(std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count(), 1.0);
}

TEST(ReadSvg, RefusesDeepNestingWithoutOverflowingTheStack) {
  std::string deep = "<svg>";
  for (int i = 0; i < 100000; ++i) deep += "<g>";
  for (int i = 0; i < 100000; ++i) deep += "</g>";
  const Problem p = only(deep + "</svg>");
  EXPECT_TRUE(says(p, "nests elements more than 256 deep")) << p.message;
  EXPECT_EQ(p.column, 5u + 3 * 256 + 2);  // the 257th <g>'s name
}

TEST(ReadSvg, RefusesAPathOverThePointBudget) {
  std::string d = "M 0 0";
  for (int i = 0; i < 60000; ++i) d += " L " + std::to_string(i % 100) + " " + std::to_string(i % 7);
  const Problem p = only(mm_drawing("<path id=\"big\" d=\"" + d + "\"/>"));
  EXPECT_TRUE(says(p, "more than 50000 points")) << p.message;
  Problems problems;
  ReadLimits limits;
  limits.max_stroke_points = 1000;  // a circle of 10 m flattens to some 2200 points at 0.01 mm
  EXPECT_FALSE(read_document(SourceFile("d.svg", mm_drawing("<path d=\"M 0 0 A 1e4 1e4 0 1 1 0 1\"/>")), problems, limits));
  ASSERT_EQ(problems.size(), 1u);
  EXPECT_TRUE(says(problems.list()[0], "more than 1000 points")) << problems.list()[0].message;
}

TEST(ReadSvg, JsonIsStillReadAsJson) {
  EXPECT_TRUE(looks_like_xml("\xEF\xBB\xBF  \n<svg/>"));
  EXPECT_FALSE(looks_like_xml(" {\"format\": \"orchid/1\"}"));
}

}  // namespace
}  // namespace orchid

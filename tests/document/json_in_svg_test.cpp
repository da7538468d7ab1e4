#include "document/json_in_svg.h"

#include <gtest/gtest.h>

#include <chrono>
#include <string>

#include "document/read_document.h"

namespace orchid {
namespace {

Problem only_problem(const SourceFile& svg, std::size_t begin, std::size_t end) {
  Problems problems;
  EXPECT_FALSE(parse_json_in_svg(svg, begin, end, problems).has_value());
  EXPECT_EQ(problems.size(), 1u);
  return problems.empty() ? Problem{} : problems.list()[0];
}

TEST(JsonInSvg, PlacesValuesInTheSvgAndAQuotedValueAtItsReference) {
  const std::string text = "<svg>\n  <metadata>{&quot;a&quot;: [1, &quot;b&quot;]}</metadata>\n</svg>\n";
  const SourceFile svg("d.svg", text);
  const std::size_t begin = text.find('{'), end = text.find("</metadata>");
  Problems problems;
  auto root = parse_json_in_svg(svg, begin, end, problems);
  ASSERT_TRUE(root) << (problems.empty() ? "" : problems.list()[0].message);
  EXPECT_EQ(root->offset, begin);
  ASSERT_EQ(root->members.size(), 1u);
  EXPECT_EQ(root->members[0].key, "a");
  EXPECT_EQ(root->members[0].key_offset, text.find("&quot;a"));  // the '&', not the ';'
  const JsonValue& list = root->members[0].value;
  ASSERT_EQ(list.items.size(), 2u);
  EXPECT_EQ(list.items[0].offset, text.find("1,"));
  EXPECT_EQ(list.items[1].string, "b");
  EXPECT_EQ(list.items[1].offset, text.find("&quot;b"));
}

TEST(JsonInSvg, TheEndOfInputIsTheEndOfTheRegionNotOfTheFile) {
  const std::string text = "<svg>\n<metadata>{\"a\": [1, 2]</metadata>\n</svg>\n";
  const SourceFile svg("d.svg", text);
  const Problem p = only_problem(svg, text.find('{'), text.find("</metadata>"));
  EXPECT_EQ(p.line, 2u);
  EXPECT_EQ(p.column, text.find("</metadata>") - text.find('\n'));  // where </metadata> starts
  EXPECT_NE(p.message.find("end of input"), std::string::npos) << p.message;
}

TEST(JsonInSvg, TheParsersContextHoldsNoBlanksFromBeforeTheRegion) {
  const std::string text = "<svg>\n" + std::string(200, ' ') + "<g data-orchid-modifiers='not json'/>\n</svg>\n";
  const SourceFile svg("d.svg", text);
  const std::size_t begin = text.find("not"), end = text.find("'/>");
  const Problem p = only_problem(svg, begin, end);
  EXPECT_EQ(p.line, 2u);
  EXPECT_EQ(p.message.find("  "), std::string::npos) << p.message;
  EXPECT_NE(p.message.find("last read: 'no'"), std::string::npos) << p.message;
}

// Review finding 1: each component's data-orchid-modifiers cost the whole file (a copy and
// a parse of it), 256 of them in 2 MiB took 4 s. Now a region costs its own length, so
// the modifiers add little to the same drawing without them.
TEST(JsonInSvg, ModifiersOfManyComponentsInALargeFileCostTheirOwnLength) {
  auto drawing = [](bool modifiers) {
    std::string g;
    for (int i = 0; i < 256; ++i)
      g += "<g id=\"p" + std::to_string(i) + "\" data-orchid-kind=\"petal\"" +
           (modifiers ? R"( data-orchid-modifiers='[{"along": [[0, 0], [0.5, 1], [1, 0]]}]')" : "") +
           R"(><path data-orchid-stroke="axis" d="M 0 0 L 0 20"/><path data-orchid-stroke="left" )"
           R"(d="M 0 0 L -5 10 L 0 20"/><path data-orchid-stroke="right" d="M 0 0 L 5 10 L 0 20"/></g>)"
           "\n";
    return R"(<svg xmlns="http://www.w3.org/2000/svg" width="100mm" height="100mm" viewBox="0 0 100 100">)" + g +
           "<desc>" + std::string(2000000 - g.size(), 'x') + "</desc></svg>\n";
  };
  auto seconds = [](const std::string& svg) {
    const auto start = std::chrono::steady_clock::now();
    Problems problems;
    auto doc = read_document(SourceFile("d.svg", svg), problems);
    EXPECT_TRUE(doc && doc->components.size() == 256u);
    return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  };
  const double without = seconds(drawing(false)), with = seconds(drawing(true));
  EXPECT_LT(with, 2 * without + 0.2) << "with modifiers " << with << " s, without " << without << " s";
}

}  // namespace
}  // namespace orchid

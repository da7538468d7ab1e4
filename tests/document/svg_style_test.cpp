#include "document/svg_style.h"

#include <gtest/gtest.h>

#include <string>

namespace orchid {
namespace {

SvgElement element(const std::string& tag) {
  SvgElement e;
  e.attributes = scan_start_tag(tag, 1);
  return e;
}

TEST(SvgStyle, TheStyleAttributeOverridesThePresentationAttribute) {
  EXPECT_TRUE(svg_display_none(element(R"(<g display="none"/>)")));
  EXPECT_FALSE(svg_display_none(element(R"(<g display="none" style="display:inline"/>)")));
  EXPECT_TRUE(svg_display_none(element(R"(<g style="fill:red; display : none !important;"/>)")));
  EXPECT_FALSE(svg_display_none(element(R"(<g style="fill:none"/>)")));
  EXPECT_EQ(svg_property(element(R"(<g style="a:1;a:2"/>)"), "a"), std::optional<std::string>("2"));
}

// Review finding 10: CSS names and keywords are case-insensitive.
TEST(SvgStyle, PropertyNamesInStyleAndKeywordsMatchInAnyCase) {
  EXPECT_TRUE(svg_display_none(element(R"(<g style="DISPLAY : none"/>)")));
  EXPECT_TRUE(svg_display_none(element(R"(<g style="Display:None"/>)")));
  EXPECT_TRUE(svg_display_none(element(R"(<g display="NONE"/>)")));
  EXPECT_FALSE(svg_display_none(element(R"(<g style="display:none; DISPLAY:inline"/>)")));  // the last wins
  EXPECT_FALSE(svg_visible(element(R"(<g style="Visibility: HIDDEN"/>)"), true));
  EXPECT_TRUE(svg_visible(element(R"(<g visibility="Visible"/>)"), false));
}

TEST(SvgStyle, VisibilityIsInheritedAndMaySayVisibleAgain) {
  EXPECT_FALSE(svg_visible(element(R"(<g visibility="hidden"/>)"), true));
  EXPECT_FALSE(svg_visible(element(R"(<g style="visibility:collapse"/>)"), true));
  EXPECT_FALSE(svg_visible(element("<g/>"), false));
  EXPECT_TRUE(svg_visible(element(R"(<g visibility="visible"/>)"), false));
  EXPECT_FALSE(svg_visible(element(R"(<g visibility="inherit"/>)"), false));
}

}  // namespace
}  // namespace orchid

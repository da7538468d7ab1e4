#include "scene/view.h"

#include <gtest/gtest.h>

namespace orchid {
namespace {

TEST(ParseView, KnowsTheFourViews) {
  EXPECT_EQ(parse_view("three-quarter"), View::ThreeQuarter);
  EXPECT_EQ(parse_view("front"), View::Front);
  EXPECT_EQ(parse_view("side"), View::Side);
  EXPECT_EQ(parse_view("top"), View::Top);
  EXPECT_FALSE(parse_view("isometric"));
  EXPECT_FALSE(parse_view("Front"));  // names are exact
}

TEST(ParseView, ReadsBackEveryViewName) {
  for (View v : {View::Front, View::ThreeQuarter, View::Side, View::Top}) EXPECT_EQ(parse_view(view_name(v)), v);
}

}  // namespace
}  // namespace orchid

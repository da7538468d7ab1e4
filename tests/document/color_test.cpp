#include "document/color.h"

#include <gtest/gtest.h>

#include <cmath>

namespace orchid {
namespace {

TEST(SrgbToLinear, KeepsBlackAndWhite) {
  EXPECT_EQ(srgb_to_linear(0), 0);
  EXPECT_EQ(srgb_to_linear(1), 1);
}

TEST(SrgbToLinear, IsAStraightLineBelowTheKneeAndAPowerAbove) {
  EXPECT_DOUBLE_EQ(srgb_to_linear(0.04), 0.04 / 12.92);
  EXPECT_DOUBLE_EQ(srgb_to_linear(0.5), std::pow(0.555 / 1.055, 2.4));
  EXPECT_NEAR(srgb_to_linear(128 / 255.0), 0.2158605, 1e-6);  // sRGB 0x80 in linear light
}

TEST(ColorFromHex, ReadsEachChannelOfRrggbb) {
  const auto c = color_from_hex("#ff8000");
  ASSERT_TRUE(c);
  EXPECT_EQ(c->r, 1);
  EXPECT_NEAR(c->g, 0.2158605, 1e-6);
  EXPECT_EQ(c->b, 0);
}

TEST(ColorFromHex, ReadsTheShortFormAsDoubledDigitsInEitherCase) {
  const auto short_form = color_from_hex("#F80"), long_form = color_from_hex("#ff8800");
  ASSERT_TRUE(short_form && long_form);
  EXPECT_EQ(short_form->r, long_form->r);
  EXPECT_EQ(short_form->g, long_form->g);
  EXPECT_EQ(short_form->b, long_form->b);
}

TEST(ColorFromHex, RefusesAnythingButHashAndThreeOrSixHexDigits) {
  for (const char* bad : {"", "#", "ff8000", "#ff80", "#ff80001", "#ff800g", "red", " #ff8000"})
    EXPECT_FALSE(color_from_hex(bad)) << bad;
}

}  // namespace
}  // namespace orchid

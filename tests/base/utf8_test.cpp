// Strict UTF-8: characters counted, invalid bytes found.
#include "base/utf8.h"

#include <gtest/gtest.h>

#include <string>

namespace orchid {
namespace {

TEST(Utf8, CountsCharactersNotBytes) {
  EXPECT_EQ(utf8_length("abc"), 3u);
  EXPECT_EQ(utf8_length("é"), 1u);
  EXPECT_EQ(utf8_length("蘭🌸"), 2u);
  EXPECT_EQ(utf8_length("a\xff"
                        "b"),
            3u);  // an invalid byte is one character
}

TEST(Utf8, FindsTheFirstInvalidByte) {
  EXPECT_EQ(utf8_first_invalid("pétale"), std::nullopt);
  EXPECT_EQ(utf8_first_invalid("ab\xff"), 2u);
  EXPECT_EQ(utf8_first_invalid("é\xc3"), 2u);                       // cut short
  EXPECT_EQ(utf8_first_invalid("\xe0\x80\xaf"), 0u);                // overlong
  EXPECT_EQ(utf8_first_invalid("x\xed\xbf\xbf"), 1u);               // a surrogate
  EXPECT_EQ(utf8_first_invalid("\xf4\x8f\xbf\xbf"), std::nullopt);  // U+10FFFF, the last
}

}  // namespace
}  // namespace orchid

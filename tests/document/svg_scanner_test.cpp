// The SVG number lexer (SVG 1.1 section 8.3.9's number, flag and comma-wsp): what a
// number is, where it ends, and what is refused.
#include "document/svg_scanner.h"

#include <gtest/gtest.h>

#include <cmath>
#include <string>

namespace orchid {
namespace {

// The numbers read one after another with separators skipped, and where reading stopped.
std::pair<std::vector<double>, std::size_t> scan(std::string_view text) {
  SvgScanner in(text);
  SvgSyntaxError error;
  std::vector<double> out;
  in.skip_space();
  double v = 0;
  while (in.at_number() && in.number(v, error)) {
    out.push_back(v);
    in.skip_separator();
  }
  return {out, in.offset()};
}

TEST(SvgScanner, NumbersEndWhereTheGrammarSays) {
  EXPECT_EQ(scan("-1-2").first, (std::vector<double>{-1, -2}));
  EXPECT_EQ(scan(".5.5").first, (std::vector<double>{0.5, 0.5}));
  EXPECT_EQ(scan("1.5.5e1").first, (std::vector<double>{1.5, 5}));
  EXPECT_EQ(scan("1e-3+2E+2").first, (std::vector<double>{0.001, 200}));
  EXPECT_EQ(scan("5. 5.e3 +.5").first, (std::vector<double>{5, 5000, 0.5}));
  // An exponent needs digits: "1em" is 1 then "em", "2e+" is 2 then "e+".
  EXPECT_EQ(scan("1em"), (std::pair{std::vector<double>{1}, std::size_t{1}}));
  EXPECT_EQ(scan("2e+"), (std::pair{std::vector<double>{2}, std::size_t{1}}));
  EXPECT_EQ(scan("3 ,4, 5"), (std::pair{std::vector<double>{3, 4, 5}, std::size_t{7}}));
}

TEST(SvgScanner, KeepsTheSignOfZeroAndUnderflowsToZero) {
  const auto [v, end] = scan("-0 1e-400 -1e-400 4.9e-324");
  ASSERT_EQ(v.size(), 4u);
  EXPECT_TRUE(std::signbit(v[0]));
  EXPECT_EQ(v[1], 0);
  EXPECT_EQ(v[2], 0);
  EXPECT_TRUE(std::signbit(v[2]));
  EXPECT_GT(v[3], 0);
}

TEST(SvgScanner, RefusesNumbersPastTheLargestDouble) {
  for (const char* text : {"1e999", "-1e309", "2e308", "0.00001e400"}) {
    SvgScanner in(text);
    SvgSyntaxError error;
    double v = 7;
    EXPECT_FALSE(in.number(v, error)) << text;
    EXPECT_EQ(v, 7) << text;
    EXPECT_EQ(in.offset(), 0u) << text;
    EXPECT_EQ(error.message, "a number is too large (" + std::string(text) + ")");
  }
  // A long one is echoed cut short.
  const std::string huge = "1" + std::string(400, '0');
  SvgScanner in(huge);
  SvgSyntaxError error;
  double v = 0;
  EXPECT_FALSE(in.number(v, error));
  EXPECT_LT(error.message.size(), 80u);
  EXPECT_NE(error.message.find("401 bytes"), std::string::npos) << error.message;
  // As long but in range: 1 followed by 300 zeros, and that over 1e300.
  const std::string long_one = "1" + std::string(300, '0') + "e-300";
  SvgScanner ok(long_one);
  ASSERT_TRUE(ok.number(v, error));
  EXPECT_DOUBLE_EQ(v, 1);
}

TEST(SvgScanner, FlagsAreOneCharacter) {
  SvgScanner in("0110");
  SvgSyntaxError error;
  bool a = true, b = false;
  ASSERT_TRUE(in.flag(a, error));
  ASSERT_TRUE(in.flag(b, error));
  EXPECT_FALSE(a);
  EXPECT_TRUE(b);
  double rest = 0;
  ASSERT_TRUE(in.number(rest, error));
  EXPECT_EQ(rest, 10);
  SvgScanner two("2");
  EXPECT_FALSE(two.flag(a, error));
  EXPECT_EQ(error.message, "arc flag must be 0 or 1");
}

TEST(SvgScanner, ASeparatorIsOneCommaAtMost) {
  SvgScanner in(" , ,1");
  EXPECT_TRUE(in.skip_separator());
  EXPECT_EQ(in.offset(), 3u);
  EXPECT_FALSE(in.at_number());
  SvgScanner none(" \t\r\n1");
  EXPECT_FALSE(none.skip_separator());
  EXPECT_TRUE(none.at_number());
}

}  // namespace
}  // namespace orchid

// SVG lengths and number lists (SVG 1.1 sections 4.2, 7.7 and 9.7.1): each unit, its
// size in millimetres, and the lists of viewBox and points with their errors.
#include "document/svg_length.h"

#include <gtest/gtest.h>

namespace orchid {
namespace {

SvgLength length_of(std::string_view text) {
  SvgSyntaxError error;
  const auto l = parse_svg_length(text, error);
  EXPECT_TRUE(l) << text << ": " << error.offset << " " << error.message;
  return l.value_or(SvgLength{});
}

TEST(SvgLength, ReadsEachUnit) {
  const struct {
    const char* text;
    double value;
    SvgUnit unit;
  } cases[] = {{"210mm", 210, SvgUnit::Mm}, {"8.5in", 8.5, SvgUnit::In}, {"600", 600, SvgUnit::None},
               {"600px", 600, SvgUnit::Px}, {"12pt", 12, SvgUnit::Pt}, {"2cm", 2, SvgUnit::Cm},
               {"3pc", 3, SvgUnit::Pc}, {"50%", 50, SvgUnit::Percent}, {"1.5em", 1.5, SvgUnit::Em},
               {"2ex", 2, SvgUnit::Ex}, {" 10mm ", 10, SvgUnit::Mm}, {"1e2mm", 100, SvgUnit::Mm},
               {"1em", 1, SvgUnit::Em}, {"10MM", 10, SvgUnit::Mm}, {"-.5e-1in", -0.05, SvgUnit::In}};
  for (const auto& c : cases) {
    const SvgLength l = length_of(c.text);
    EXPECT_DOUBLE_EQ(l.value, c.value) << c.text;
    EXPECT_EQ(l.unit, c.unit) << c.text;
  }
}

TEST(SvgLength, UnitsInMillimetres) {
  EXPECT_DOUBLE_EQ(96 * *svg_unit_mm(SvgUnit::Px), 25.4);
  EXPECT_DOUBLE_EQ(96 * *svg_unit_mm(SvgUnit::None), 25.4);
  EXPECT_DOUBLE_EQ(*svg_unit_mm(SvgUnit::Mm), 1);
  EXPECT_DOUBLE_EQ(*svg_unit_mm(SvgUnit::Cm), 10);
  EXPECT_DOUBLE_EQ(*svg_unit_mm(SvgUnit::In), 25.4);
  EXPECT_DOUBLE_EQ(72 * *svg_unit_mm(SvgUnit::Pt), 25.4);
  EXPECT_DOUBLE_EQ(*svg_unit_mm(SvgUnit::Pc), 12 * *svg_unit_mm(SvgUnit::Pt));
  EXPECT_FALSE(svg_unit_mm(SvgUnit::Percent));
  EXPECT_FALSE(svg_unit_mm(SvgUnit::Em));
  EXPECT_FALSE(svg_unit_mm(SvgUnit::Ex));
}

TEST(SvgLength, ErrorsNameTheirOffset) {
  const struct {
    const char* text;
    std::size_t offset;
    const char* message;
  } cases[] = {{"", 0, "expected a number, found the end"},
               {"mm", 0, "expected a number, found 'm'"},
               {"10km", 2, "'km' is not an SVG unit (px, mm, cm, in, pt, pc, %, em, ex)"},
               {"1e", 1, "'e' is not an SVG unit (px, mm, cm, in, pt, pc, %, em, ex)"},
               {"10 mm", 3, "expected the end of the length, found 'mm'"},
               {"1e999mm", 0, "a number is too large (1e999)"}};
  for (const auto& c : cases) {
    SvgSyntaxError error;
    EXPECT_FALSE(parse_svg_length(c.text, error)) << c.text;
    EXPECT_EQ(error.offset, c.offset) << c.text;
    EXPECT_EQ(error.message, c.message) << c.text;
  }
}

std::vector<double> numbers(std::string_view text, std::size_t max_count = 0) {
  SvgSyntaxError error;
  const auto n = parse_svg_numbers(text, error, max_count);
  EXPECT_TRUE(n) << text << ": " << error.offset << " " << error.message;
  return n.value_or(std::vector<double>{});
}

TEST(SvgNumbers, ReadsListsSeparatedByCommasOrWhiteSpace) {
  EXPECT_EQ(numbers("0 0 210 297"), (std::vector<double>{0, 0, 210, 297}));
  EXPECT_EQ(numbers(" 0,0, 210 ,297 "), (std::vector<double>{0, 0, 210, 297}));
  EXPECT_EQ(numbers("1-2.5.5e1"), (std::vector<double>{1, -2.5, 5}));
  EXPECT_TRUE(numbers("").empty());
  EXPECT_TRUE(numbers(" \n").empty());
  EXPECT_EQ(numbers("1 2", 2).size(), 2u);
}

TEST(SvgNumbers, ErrorsNameTheirOffset) {
  const struct {
    const char* text;
    std::size_t max_count;
    std::size_t offset;
    const char* message;
  } cases[] = {{"1,,2", 0, 2, "expected a number, found ','"},
               {"1 2,", 0, 4, "expected a number after ','"},
               {",1", 0, 0, "expected a number, found ','"},
               {"1 2 x", 0, 4, "expected a number, found 'x'"},
               {"1 2 3", 2, 4, "more than 2 numbers"},
               {"0 0 1e999 1", 0, 4, "a number is too large (1e999)"}};
  for (const auto& c : cases) {
    SvgSyntaxError error;
    EXPECT_FALSE(parse_svg_numbers(c.text, error, c.max_count)) << c.text;
    EXPECT_EQ(error.offset, c.offset) << c.text;
    EXPECT_EQ(error.message, c.message) << c.text;
  }
}

}  // namespace
}  // namespace orchid

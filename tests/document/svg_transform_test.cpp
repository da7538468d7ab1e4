// SVG transform lists (SVG 1.1 section 7.6): each transform's matrix (section 7.4),
// composition left to right, separators, and each error with its offset.
#include "document/svg_transform.h"

#include <gtest/gtest.h>

#include <cmath>

namespace orchid {
namespace {

Affine transform(std::string_view text) {
  SvgSyntaxError error;
  const auto t = parse_svg_transform(text, error);
  EXPECT_TRUE(t) << text << ": " << error.offset << " " << error.message;
  return t.value_or(Affine{});
}

void expect_maps(std::string_view text, Vec2 p, Vec2 expected, double eps = 1e-12) {
  const Vec2 q = transform(text).apply(p);
  EXPECT_NEAR(q.x, expected.x, eps) << text;
  EXPECT_NEAR(q.y, expected.y, eps) << text;
}

TEST(SvgTransform, EachTransformIsItsMatrix) {
  expect_maps("matrix(1 2 3 4 5 6)", {1, 1}, {1 + 3 + 5, 2 + 4 + 6});
  expect_maps("translate(10)", {1, 1}, {11, 1});
  expect_maps("translate(10 20)", {1, 1}, {11, 21});
  expect_maps("scale(2)", {1, 3}, {2, 6});
  expect_maps("scale(2 -1)", {1, 3}, {2, -3});
  expect_maps("rotate(90)", {1, 0}, {0, 1}, 0);  // exact at right angles
  expect_maps("rotate(-90)", {1, 0}, {0, -1}, 0);
  expect_maps("rotate(180)", {1, 2}, {-1, -2}, 0);
  expect_maps("rotate(30)", {1, 0}, {std::sqrt(3.0) / 2, 0.5});
  expect_maps("rotate(90 10 10)", {10, 10}, {10, 10});
  expect_maps("rotate(90 10 10)", {11, 10}, {10, 11});
  expect_maps("skewX(45)", {0, 1}, {1, 1});
  expect_maps("skewY(45)", {1, 0}, {1, 1});
}

TEST(SvgTransform, AListAppliesItsLastTransformFirst) {
  expect_maps("translate(10) scale(2)", {1, 1}, {12, 2});
  expect_maps("scale(2) translate(10)", {1, 1}, {22, 2});
  expect_maps("translate(10) rotate(90)", {1, 0}, {10, 1});
  expect_maps("rotate(90) translate(10)", {1, 0}, {0, 11});
}

TEST(SvgTransform, SeparatorsAreCommasOrWhiteSpace) {
  for (const char* text : {"translate(10,20) scale(2)", "translate(10, 20),scale(2)", " translate( 10 , 20 ) , scale(2) ",
                           "translate(10 20)scale(2)", "translate(1e1-2e1)\nscale(+2)", "translate(10\t20)\r\nscale(2.)"}) {
    const Vec2 q = transform(text).apply({1, 1});
    const double y = std::string_view(text).find("-2e1") != std::string_view::npos ? -18 : 22;
    EXPECT_NEAR(q.x, 12, 1e-12) << text;
    EXPECT_NEAR(q.y, y, 1e-12) << text;
  }
}

TEST(SvgTransform, AnEmptyListIsTheIdentity) {
  for (const char* text : {"", "  ", "\n\t"}) {
    const Affine t = transform(text);
    EXPECT_EQ(t.apply({3, 4}), (Vec2{3, 4}));
  }
}

TEST(SvgTransform, ErrorsNameTheTransformOrNumberAndItsOffset) {
  const struct {
    const char* text;
    std::size_t offset;
    const char* message;
  } cases[] = {
      {"translate(1,2,3)", 0, "'translate' takes 1 or 2 numbers"},
      {"scale(1) rotate(1 2)", 9, "'rotate' takes 1 or 3 numbers, found 2"},
      {"matrix(1 2 3 4 5)", 0, "'matrix' takes 6 numbers, found 5"},
      {"scale()", 0, "'scale' takes 1 or 2 numbers, found 0"},
      {"skewX(1 2)", 0, "'skewX' takes 1 number"},
      {"scale(1) foo(1)", 9, "'foo' is not an SVG transform"},
      {"Scale(2)", 0, "'Scale' is not an SVG transform"},
      {"scale(1e999)", 6, "a number is too large (1e999)"},
      {"scale(2", 7, "expected ')' to close 'scale('"},
      {"scale 2", 6, "expected '(' after 'scale'"},
      {"scale(2,)", 8, "expected a number before ')'"},
      {"scale(2 x)", 8, "expected a number, found 'x'"},
      {"translate(1),", 13, "expected a transform after ','"},
      {"translate(1),,scale(2)", 13, "expected a transform, found ','"},
      {"(1)", 0, "expected a transform, found '('"},
      {"scale(1e200) scale(1e200)", 13, "the transform's numbers are too large"},
  };
  for (const auto& c : cases) {
    SvgSyntaxError error;
    EXPECT_FALSE(parse_svg_transform(c.text, error)) << c.text;
    EXPECT_EQ(error.offset, c.offset) << c.text;
    EXPECT_EQ(error.message, c.message) << c.text;
  }
}

TEST(Affine, MaxScaleIsTheLargerSingularValueAtAnyMagnitude) {
  EXPECT_DOUBLE_EQ((Affine{3, 0, 0, 2, 7, 7}).max_scale(), 3);
  EXPECT_NEAR((Affine{1, 0, 1, 1, 0, 0}).max_scale(), (1 + std::sqrt(5.0)) / 2, 1e-15);  // a shear
  // Entries whose squares' squares overflow (past 1e77) or vanish (under 1e-77).
  EXPECT_DOUBLE_EQ((Affine{1e80, 0, 0, 1, 0, 0}).max_scale(), 1e80);
  EXPECT_DOUBLE_EQ((Affine{0, 1e160, -1e160, 0, 0, 0}).max_scale(), 1e160);
  EXPECT_DOUBLE_EQ((Affine{1e-160, 0, 0, 1e-200, 0, 0}).max_scale(), 1e-160);
  EXPECT_EQ((Affine{0, 0, 0, 0, 1, 1}).max_scale(), 0);
  EXPECT_TRUE(std::isinf((Affine{1.5e308, 0, 1.5e308, 0, 0, 0}).max_scale()));  // 2.1e308: past the doubles
}

}  // namespace
}  // namespace orchid

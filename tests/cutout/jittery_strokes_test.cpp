// Hand-drawn strokes get the fold analysis of the shapes they trace (issue 12, sculpture
// paper section 6.3: the outline's points "evenly spaced and relatively smooth"): noise
// of up to 2% of the shape's size, at any sampling density, changes neither the number
// nor the kinds of the fold axes.
#include <gtest/gtest.h>

#include <algorithm>
#include <cstdio>
#include <tuple>

#include "cgal/ring_is_simple.h"
#include "cutout_shapes.h"
#include "geometry/polyline.h"
#include "preprocess/smooth_stroke.h"
#include "shapes.h"

namespace orchid {
namespace {

std::vector<FoldAxis::Kind> kinds(const FoldAnalysis& a) {
  std::vector<FoldAxis::Kind> out;
  for (const FoldAxis& x : a.axes) out.push_back(x.kind);
  std::sort(out.begin(), out.end());
  return out;
}

double size_of(const std::vector<Vec2>& shape) {
  Box2 box;
  for (Vec2 p : shape) box.add(p);
  return std::max(box.size().x, box.size().y);
}

// The clean shape's axes against those of jittery copies: `counts` points (a hundred,
// about one a spacing, to a tablet's thousands), noise of up to `most` of its size (0
// to 2%), three seeds. `detail` 0 stands for the default spacing.
void expect_same_axes(const char* name, const std::vector<Vec2>& clean, double detail,
                      std::vector<std::size_t> counts = {100, 200, 500, 2000, 5000}, double most = 0.02) {
  const auto spacing = [&](const std::vector<Vec2>& s) { return detail > 0 ? detail : default_spacing(s); };
  const FoldAnalysis reference = test::analyze(clean, spacing(clean));
  for (std::size_t n : counts)
    for (double noise : {0.0, 0.005, 0.01, 0.015, 0.02})
      if (noise <= most)
      for (unsigned seed : {1u, 2u, 3u}) {
        const auto stroke = test::jittery(clean, n, noise * size_of(clean), seed);
        const auto ring = test::prepared(stroke, spacing(stroke));
        if (ring.empty()) {
          auto r = prepare_outline(stroke, spacing(stroke));
          ADD_FAILURE() << name << ": " << n << " points, noise " << noise << ", seed " << seed << ": " << std::get<OutlineProblem>(r).message;
          continue;
        }
        const FoldAnalysis a = analyze_folds(ring, {0, 0});
        EXPECT_EQ(kinds(a), kinds(reference))
            << name << ": " << n << " points, noise " << noise << ", seed " << seed << ": " << a.axes.size()
            << " axes, " << a.areas.size() << " areas on " << a.mesh.vertices.size() << " points";
      }
}

TEST(JitteryStrokes, ACircleKeepsItsOneDefaultAxis) {
  const auto clean = test::circle(400, 10);
  ASSERT_EQ(kinds(test::analyze(clean, default_spacing(clean))), std::vector<FoldAxis::Kind>{FoldAxis::Kind::Default});
  expect_same_axes("circle", clean, 0);
}

TEST(JitteryStrokes, TheMittenKeepsItsThumbsAxis) {
  // Pruning eats the palm and the thumb down to one chain with no junction, so the axis
  // is section 6.3's first complication's. It used to be fragile: a junction cutting
  // the palm's top a point or two above the notch gave a second axis across the palm
  // in 5 to 30% of 20 seeds from 1% of noise up (fallback_axes.h's lobes), and the
  // thumb's junction could fall out of those tried. Over 20 seeds, no stroke of the grid
  // below gets another axis now; in 1 to 6 of 20 at 100 to 500 points the thumb's axis
  // ends 2 to 12 mm from the clean one's, on a chord nearer the thumb's tip.
  expect_same_axes("mitten", test::mitten(), 0.8);
}

TEST(JitteryStrokes, TheJitteryMittenFoldsAtTheThumbsBase) {
  // Seeds that once had a second axis across the palm (100 points, 1%, seed 8; 200
  // points, 1%, seed 1), the palm's and the thumb tip's (2000 points, 1.5%, seed 2) or
  // only the palm's, its chord standing out more than the thumb's (100 points, 0.5%,
  // seed 10): the one axis is the clean mitten's, within a spacing or two at both ends.
  const FoldAxis clean = test::analyze(test::mitten(), 0.8).axes.at(0);
  for (auto [n, noise, seed] : {std::tuple{100, 0.01, 8u}, std::tuple{200, 0.01, 1u}, std::tuple{2000, 0.015, 2u},
                                std::tuple{100, 0.005, 10u}}) {
    const auto stroke = test::jittery(test::mitten(), static_cast<std::size_t>(n), noise * size_of(test::mitten()), seed);
    const FoldAnalysis a = test::analyze(stroke, 0.8);
    ASSERT_EQ(a.axes.size(), 1u) << n << " points, noise " << noise << ", seed " << seed;
    const FoldAxis& x = a.axes[0];
    const double ends = std::min(std::max(distance(x.from, clean.from), distance(x.to, clean.to)),
                                 std::max(distance(x.from, clean.to), distance(x.to, clean.from)));
    EXPECT_LT(ends, 2.0) << n << " points, noise " << noise << ", seed " << seed;
  }
}

TEST(JitteryStrokes, AStarKeepsItsPoints) { expect_same_axes("star", test::star(), 1.0); }

TEST(JitteryStrokes, ASquareKeepsItsCorners) { expect_same_axes("square", test::rectangle(20, 20), 0); }

TEST(JitteryStrokes, AJitteryStrokeOfAHundredPointsIsSmoothed) {
  // A hundred points round a shape are about a spacing apart, as a polygon's points a
  // user placed one by one may be; their roughness tells jitter from drawn corners.
  const auto square = test::jittery(test::rectangle(20, 20), 100, 0.4, 1);  // 2% of its size
  EXPECT_TRUE(smooth_stroke(square, default_spacing(square)).smoothed);
  const auto clean = test::rectangle(20, 20);
  EXPECT_EQ(kinds(test::analyze(square, default_spacing(square))), kinds(test::analyze(clean, default_spacing(clean))));
  const auto star = test::jittery(test::star(), 100, 0.76, 3);  // 2% of its size
  ASSERT_FALSE(ring_is_simple(star));  // taken as drawn, it was refused
  EXPECT_TRUE(std::holds_alternative<PreparedOutline>(prepare_outline(star, 1.0)));
  EXPECT_EQ(kinds(test::analyze(star, 1.0)), kinds(test::analyze(test::star(), 1.0)));
  // The clean polygon is not rough: taken exactly as drawn.
  EXPECT_FALSE(smooth_stroke(test::star(), 1.0).smoothed);
}

TEST(JitteryStrokes, ATabletsCircleGetsAsManyOutlinePointsAsTheCleanOne) {
  // The figures: 734 outline points, 94 axes and 188 areas before smoothing.
  const auto clean = test::circle(2000, 10);
  auto stroke = test::jittery(clean, 2000, 0.15, 7);
  for (std::size_t i = 100; i < 2000; i += 300) std::swap(stroke[i], stroke[i + 1]);  // the pen doubles back
  ASSERT_FALSE(ring_is_simple(stroke));  // the jitter crosses itself: it used to be refused
  const auto ring = test::prepared(stroke, default_spacing(stroke));
  const auto clean_ring = test::prepared(clean, default_spacing(clean));
  EXPECT_NEAR(double(ring.size()), double(clean_ring.size()), 0.05 * double(clean_ring.size()));
  const FoldAnalysis a = analyze_folds(ring, {0, 0});
  EXPECT_EQ(kinds(a), std::vector<FoldAxis::Kind>{FoldAxis::Kind::Default});
  std::printf("jittery circle: %zu outline points (clean %zu), %zu axes, %zu areas\n", ring.size(), clean_ring.size(),
              a.axes.size(), a.areas.size());
}

TEST(JitteryStrokes, AJitteryFigureEightIsStillRefusedWhereItCrosses) {
  // Two loops of radius 10 meeting at the origin, drawn with 2000 points and jitter.
  std::vector<Vec2> eight;
  for (int i = 0; i < 400; ++i) {
    const double t = 2 * M_PI * i / 400.0;
    eight.push_back({10 * std::sin(t), 5 * std::sin(2 * t)});
  }
  const auto stroke = test::jittery(eight, 2000, 0.15, 4);
  auto r = prepare_outline(stroke, default_spacing(stroke));
  ASSERT_TRUE(std::holds_alternative<OutlineProblem>(r));
  const OutlineProblem& p = std::get<OutlineProblem>(r);
  EXPECT_EQ(p.kind, OutlineProblem::Kind::SelfCrossing);
  EXPECT_LT(length(p.where), 0.5) << p.message;
  // The edges it names are the input's, near the middle of the stroke and at its ends.
  EXPECT_TRUE(p.point < 100 || p.point > 1900 || (p.point > 900 && p.point < 1100)) << p.message;
  EXPECT_NE(p.message.find("crosses itself at"), std::string::npos) << p.message;
}

}  // namespace
}  // namespace orchid

#include "preprocess/stroke_roughness.h"

#include <gtest/gtest.h>

#include <cmath>

#include "preprocess/smooth_stroke.h"
#include "shapes.h"

namespace orchid {
namespace {

// samples/cutouts/trefoil.json's shape: 120 points of r = 12 + 8 cos 3t.
std::vector<Vec2> trefoil() {
  std::vector<Vec2> out;
  for (int i = 0; i < 120; ++i) {
    const double t = 2 * M_PI * i / 120.0, r = 12 + 8 * std::cos(3 * t);
    out.push_back({r * std::cos(t), r * std::sin(t)});
  }
  return out;
}

double roughness_at(const std::vector<Vec2>& stroke, double spacing) {
  // smooth_stroke returns a clean stroke of few points as drawn: smooth it as a dense one is.
  std::vector<Vec2> dense;
  for (std::size_t i = 0; i < stroke.size(); ++i)
    for (int k = 0; k < 8; ++k) dense.push_back(lerp(stroke[i], stroke[(i + 1) % stroke.size()], k / 8.0));
  return roughness(stroke, smooth_stroke(dense, spacing).ring);
}

TEST(StrokeRoughness, TurnsOnceRoundAConvexRingAndMoreRoundAStar) {
  EXPECT_NEAR(absolute_turning(test::rectangle(20, 10)), 2 * M_PI, 1e-12);
  EXPECT_NEAR(absolute_turning(test::circle(100, 10)), 2 * M_PI, 1e-9);
  EXPECT_GT(absolute_turning(test::star()), 5 * M_PI);  // its inner corners turn back
}

TEST(StrokeRoughness, JitterReversesItsTurnAtEveryOtherVertexACleanCurveAtItsInflections) {
  EXPECT_EQ(turn_reversals(test::circle(100, 10)), 0u);
  EXPECT_EQ(turn_reversals(trefoil()), 6u);
  EXPECT_EQ(turn_reversals(test::star()), 10u);
  EXPECT_GT(turn_reversals(test::jittery(test::circle(400, 10), 100, 0.1, 1)), 30u);
}

TEST(StrokeRoughness, ACleanPolygonOrCurveIsNotRough) {
  // The bundled samples' shapes: a smoothing that keeps corners keeps their turning.
  EXPECT_LT(roughness_at(test::mitten(), 0.8), 1.1);
  EXPECT_LT(roughness_at(test::star(), 1.0), 1.1);
  EXPECT_LT(roughness_at(trefoil(), 1.0), 1.25);
  EXPECT_LT(roughness_at(test::circle(100, 10), 0.65), 1.1);
}

TEST(StrokeRoughness, AHundredJitteryPointsAreRough) {
  // A hundred points round the mitten, about a spacing apart, with 1% of its size in noise.
  const auto stroke = test::jittery(test::mitten(), 100, 0.31, 1);
  EXPECT_GT(roughness(stroke, smooth_stroke(stroke, 0.8).ring), 2 * kRoughStroke);
}

TEST(StrokeRoughness, MeasuresTheJittersAmplitude) {
  // Offsets uniform in [-a, a] have a standard deviation of a / sqrt(3).
  EXPECT_LT(jitter_amplitude(test::circle(400, 10)), 1e-3);
  EXPECT_LT(jitter_amplitude(test::jittery(test::star(), 2000, 0, 1)), 1e-9);  // its ten corners are no jitter
  // Over chords of a spacing (0.8, 1 point or 20 apart), whether drawn with 100 or 2000 points.
  for (std::size_t n : {100, 2000}) {
    const double a = 0.4;
    const double measured = jitter_amplitude(test::jittery(test::rectangle(20, 20), n, a, 3), n / 100);
    EXPECT_NEAR(measured, a / std::sqrt(3.0), 0.25 * a / std::sqrt(3.0)) << n;
  }
}

}  // namespace
}  // namespace orchid

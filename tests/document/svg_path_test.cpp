// SVG path data (SVG 1.1 section 8.3, arcs by appendix F.6): every command, implicit
// repetition, S/T reflection, arcs against the true ellipse through any affine map, the
// tolerance both ways (points on the curve, chords near it), the budget, and each error
// with its offset. Key points of Inkscape-written paths are checked by hand.
#include "document/svg_path.h"

#include <gtest/gtest.h>

#include <chrono>
#include <cmath>
#include <functional>
#include <string>

#include "document/svg_transform.h"

namespace orchid {
namespace {

using Curve = std::function<Vec2(double)>;

std::vector<SvgSubpath> flatten(std::string_view d, double tolerance = 0.01, const Affine& t = {},
                                std::size_t max_points = 0) {
  std::vector<SvgSubpath> out;
  SvgSyntaxError error;
  EXPECT_TRUE(flatten_svg_path(d, t, {tolerance, max_points}, out, error))
      << d << ": " << error.offset << " " << error.message;
  return out;
}

SvgSyntaxError failure(std::string_view d, std::size_t max_points = 0, const Affine& t = {}) {
  std::vector<SvgSubpath> out;
  SvgSyntaxError error;
  EXPECT_FALSE(flatten_svg_path(d, t, {0.01, max_points}, out, error)) << d;
  return error;
}

std::vector<Vec2> points_of(std::string_view d, double tolerance = 0.01, const Affine& t = {}) {
  const auto out = flatten(d, tolerance, t);
  EXPECT_EQ(out.size(), 1u) << d;
  return out.empty() ? std::vector<Vec2>{} : out.front().points;
}

void expect_same_points(const std::vector<Vec2>& a, const std::vector<Vec2>& b, double eps = 1e-9) {
  ASSERT_EQ(a.size(), b.size());
  for (std::size_t i = 0; i < a.size(); ++i) {
    EXPECT_NEAR(a[i].x, b[i].x, eps) << "point " << i;
    EXPECT_NEAR(a[i].y, b[i].y, eps) << "point " << i;
  }
}

bool has_point(const std::vector<Vec2>& points, Vec2 p, double eps = 1e-9) {
  for (const Vec2& q : points)
    if (distance(p, q) <= eps) return true;
  return false;
}

// The distance from q to the curve over [t0, t1]: the nearest of many samples, refined by
// golden-section search between its neighbours.
double distance_to_curve(Vec2 q, const Curve& c, double t0, double t1) {
  constexpr int kSamples = 4000;
  int best = 0;
  double best_d = INFINITY;
  for (int i = 0; i <= kSamples; ++i) {
    const double d = distance(q, c(t0 + (t1 - t0) * i / kSamples));
    if (d < best_d) best_d = d, best = i;
  }
  double lo = t0 + (t1 - t0) * std::max(0, best - 1) / kSamples;
  double hi = t0 + (t1 - t0) * std::min(kSamples, best + 1) / kSamples;
  const double g = (std::sqrt(5.0) - 1) / 2;
  for (int k = 0; k < 80; ++k) {
    const double a = hi - g * (hi - lo), b = lo + g * (hi - lo);
    if (distance(q, c(a)) < distance(q, c(b))) hi = b; else lo = a;
  }
  return std::min(best_d, distance(q, c((lo + hi) / 2)));
}

double distance_to_polyline(Vec2 q, const std::vector<Vec2>& p, bool closed) {
  double best = INFINITY;
  const std::size_t n = closed ? p.size() : p.size() - 1;
  for (std::size_t i = 0; i < n; ++i) {
    const Vec2 a = p[i], b = p[(i + 1) % p.size()], ab = b - a;
    const double len2 = dot(ab, ab);
    const double t = len2 > 0 ? std::clamp(dot(q - a, ab) / len2, 0.0, 1.0) : 0.0;
    best = std::min(best, distance(q, a + ab * t));
  }
  return best;
}

struct Deviation {
  double vertex = 0, chord = 0, curve = 0;  // the worst of each
};

// How far the polyline strays from the curve: its vertices and its chords' midpoints
// from the curve, and the curve's points from the polyline.
Deviation deviation(const std::vector<Vec2>& p, bool closed, const Curve& c, double t0, double t1) {
  Deviation d;
  for (std::size_t i = 0; i < p.size(); ++i) {
    d.vertex = std::max(d.vertex, distance_to_curve(p[i], c, t0, t1));
    if (i + 1 < p.size() || closed)
      d.chord = std::max(d.chord, distance_to_curve((p[i] + p[(i + 1) % p.size()]) * 0.5, c, t0, t1));
  }
  for (int i = 0; i <= 2000; ++i) d.curve = std::max(d.curve, distance_to_polyline(c(t0 + (t1 - t0) * i / 2000), p, closed));
  return d;
}

Vec2 cubic_at(Vec2 p0, Vec2 p1, Vec2 p2, Vec2 p3, double t) {
  const double s = 1 - t;
  return p0 * (s * s * s) + p1 * (3 * s * s * t) + p2 * (3 * s * t * t) + p3 * (t * t * t);
}

// ---------------------------------------------------------------- commands

TEST(SvgPath, EveryRelativeCommandGivesTheSamePointsAsItsAbsoluteCounterpart) {
  const std::pair<const char*, const char*> pairs[] = {
      {"M 10 20 L 30 40 L 35 45", "m 10 20 l 20 20 l 5 5"},
      {"M 10 20 H 30 H 5", "m 10 20 h 20 h -25"},
      {"M 10 20 V 30 V 5", "m 10 20 v 10 v -25"},
      {"M 10 20 C 15 30 25 30 30 20 C 35 10 40 10 45 20", "m 10 20 c 5 10 15 10 20 0 c 5 -10 10 -10 15 0"},
      {"M 10 20 C 15 30 25 30 30 20 S 40 10 45 20", "m 10 20 c 5 10 15 10 20 0 s 10 -10 15 0"},
      {"M 10 20 Q 20 40 30 20 Q 40 0 50 20", "m 10 20 q 10 20 20 0 q 10 -20 20 0"},
      {"M 10 20 Q 20 40 30 20 T 50 20", "m 10 20 q 10 20 20 0 t 20 0"},
      {"M 10 20 A 10 5 30 0 1 30 25 A 8 8 0 1 0 40 20", "m 10 20 a 10 5 30 0 1 20 5 a 8 8 0 1 0 10 -5"},
      {"M 10 20 L 30 20 L 30 40 Z M 50 50 L 60 60", "m 10 20 l 20 0 l 0 20 z m 40 30 l 10 10"},
  };
  for (const auto& [absolute, relative] : pairs) {
    SCOPED_TRACE(absolute);
    const auto a = flatten(absolute), r = flatten(relative);
    ASSERT_EQ(a.size(), r.size());
    for (std::size_t i = 0; i < a.size(); ++i) {
      expect_same_points(a[i].points, r[i].points);
      EXPECT_EQ(a[i].closed, r[i].closed);
    }
  }
}

TEST(SvgPath, ZLetsTheNextRelativeMoveStartAtTheClosedSubpathsFirstPoint) {
  const auto out = flatten("M 10 10 L 20 10 L 20 20 Z m 5 5 l 1 0");
  ASSERT_EQ(out.size(), 2u);
  expect_same_points(out[1].points, {{15, 15}, {16, 15}});
}

TEST(SvgPath, ACommandAfterZStartsANewSubpathAtTheClosedOnesStart) {
  const auto out = flatten("M 0 0 L 10 0 L 10 10 Z L 5 5");
  ASSERT_EQ(out.size(), 2u);
  EXPECT_TRUE(out[0].closed);
  EXPECT_FALSE(out[1].closed);
  expect_same_points(out[1].points, {{0, 0}, {5, 5}});
}

TEST(SvgPath, ExtraPairsAfterAMovetoAreLinetosAndRepeatedGroupsAreCommandsAtTheirNumbers) {
  const auto out = flatten("M 1 1 2 2 3 3 m 1 1 2 2");
  ASSERT_EQ(out.size(), 2u);
  expect_same_points(out[0].points, {{1, 1}, {2, 2}, {3, 3}});
  expect_same_points(out[1].points, {{4, 4}, {6, 6}});  // the first m pair is relative to (3, 3)
  EXPECT_EQ(out[0].offsets, (std::vector<std::size_t>{0, 6, 10}));
  EXPECT_EQ(out[1].offsets, (std::vector<std::size_t>{14, 20}));
}

TEST(SvgPath, AFirstRelativeMovetoIsAbsolute) { expect_same_points(points_of("m 5 6 l 1 0"), {{5, 6}, {6, 6}}); }

TEST(SvgPath, ReadsNumbersWrittenWithoutSeparators) {
  expect_same_points(points_of("M.5.5-1-2 1e-3 1E2,+3,-4e+1"), {{0.5, 0.5}, {-1, -2}, {0.001, 100}, {3, -40}});
  expect_same_points(points_of("M0,0L10,0l0-10"), {{0, 0}, {10, 0}, {10, -10}});
  expect_same_points(points_of("  M 0 , 0 \t\n L\r10 ,0  "), {{0, 0}, {10, 0}});
}

TEST(SvgPath, NumbersTooSmallForADoubleAreZero) { expect_same_points(points_of("M 1e-999 2 L 3 4"), {{0, 2}, {3, 4}}); }

TEST(SvgPath, EmptyDataHasNoSubpaths) {
  EXPECT_TRUE(flatten("").empty());
  EXPECT_TRUE(flatten(" \n\t").empty());
}

TEST(SvgPath, AMovetoAloneDrawsNothing) {
  EXPECT_TRUE(flatten("M 1 1").empty());
  const auto out = flatten("M 0 0 M 5 5 L 6 6 M 9 9");
  ASSERT_EQ(out.size(), 1u);
  expect_same_points(out[0].points, {{5, 5}, {6, 6}});
}

TEST(SvgPath, ConsecutiveDuplicatePointsAreDropped) {
  expect_same_points(points_of("M 0 0 L 0 0 L 1 1 L 1 1 H 1 V 1 Q 1 1 1 1"), {{0, 0}, {1, 1}});
}

TEST(SvgPath, ZClosesWithoutRepeatingTheFirstPoint) {
  for (const char* d : {"M 0 0 L 10 0 L 10 10 Z", "M 0 0 L 10 0 L 10 10 L 0 0 Z", "M0 0 H10 V10 L0 0z",
                        "m 0.1,0.2 l 0.7,0 l 0,0.3 l -0.7,-0.3 z"}) {
    SCOPED_TRACE(d);
    const auto out = flatten(d);
    ASSERT_EQ(out.size(), 1u);
    EXPECT_TRUE(out[0].closed);
    EXPECT_EQ(out[0].points.size(), 3u);
    EXPECT_EQ(out[0].offsets.size(), 3u);
  }
  const auto open = flatten("M 0 0 L 10 0 L 10 10 L 0 0");
  EXPECT_FALSE(open[0].closed);
  EXPECT_EQ(open[0].points.size(), 4u);
}

// ---------------------------------------------------------------- Béziers

TEST(SvgPath, CubicsAndQuadraticsEndExactlyAtTheirEndpointsAndLieOnTheirCurve) {
  const Vec2 p0{10, 20}, p1{15, 0}, p2{40, 60}, p3{50, 20};
  const auto cubic = points_of("M 10 20 C 15 0 40 60 50 20");
  EXPECT_EQ(cubic.front(), p0);
  EXPECT_EQ(cubic.back(), p3);
  const Curve c = [&](double t) { return cubic_at(p0, p1, p2, p3, t); };
  const Deviation d = deviation(cubic, false, c, 0, 1);
  EXPECT_LT(d.vertex, 1e-9);  // subdivision points are the curve's own
  EXPECT_LE(d.chord, 0.01);
  EXPECT_LE(d.curve, 0.01);
  EXPECT_GT(d.chord, 0.01 / 8);  // and no finer than it needs

  const auto quad = points_of("M 0 0 Q 50 80 100 0", 0.05);
  EXPECT_EQ(quad.front(), (Vec2{0, 0}));
  EXPECT_EQ(quad.back(), (Vec2{100, 0}));
  const Curve q = [](double t) { return Vec2{100 * t, 2 * t * (1 - t) * 80}; };
  const Deviation dq = deviation(quad, false, q, 0, 1);
  EXPECT_LT(dq.vertex, 1e-9);
  EXPECT_LE(dq.chord, 0.05);
  EXPECT_LE(dq.curve, 0.05);
}

TEST(SvgPath, ATighterToleranceGivesMorePoints) {
  const std::size_t coarse = points_of("M 0 0 C 0 50 100 50 100 0", 0.1).size();
  const std::size_t fine = points_of("M 0 0 C 0 50 100 50 100 0", 0.001).size();
  EXPECT_GT(fine, 4 * coarse);  // chord error falls as the square of the step
}

TEST(SvgPath, SmoothCurvesReflectThePreviousControlPoint) {
  expect_same_points(points_of("M 0 0 C 0 10 10 10 10 0 S 20 -10 20 0"),
                     points_of("M 0 0 C 0 10 10 10 10 0 C 10 -10 20 -10 20 0"));
  expect_same_points(points_of("M 0 0 C 0 10 10 10 10 0 S 20 -10 20 0 S 30 10 30 0"),
                     points_of("M 0 0 C 0 10 10 10 10 0 C 10 -10 20 -10 20 0 C 20 10 30 10 30 0"));
  expect_same_points(points_of("M 0 0 Q 5 10 10 0 T 20 0 T 30 0"),
                     points_of("M 0 0 Q 5 10 10 0 Q 15 -10 20 0 Q 25 10 30 0"));
}

TEST(SvgPath, SmoothCurvesAfterOtherCommandsStartWithTheCurrentPoint) {
  // S after a line: the first control point is the current point (section 8.3.6).
  expect_same_points(points_of("M 0 0 L 10 0 S 20 10 30 0"), points_of("M 0 0 L 10 0 C 10 0 20 10 30 0"));
  // S after a quadratic does not reflect it, nor T after a cubic: each reflects its own kind.
  expect_same_points(points_of("M 0 0 Q 5 10 10 0 S 20 10 30 0"),
                     points_of("M 0 0 Q 5 10 10 0 C 10 0 20 10 30 0"));
  // T after a line is a line (its control point is the current point).
  expect_same_points(points_of("M 0 0 L 10 0 T 20 5"), {{0, 0}, {10, 0}, {20, 5}});
  expect_same_points(points_of("M 0 0 C 0 10 10 10 10 0 T 20 5"),
                     points_of("M 0 0 C 0 10 10 10 10 0 L 20 5"));
}

// ---------------------------------------------------------------- arcs

TEST(SvgPath, ACircleOfTwoArcsStaysWithinToleranceOfTheTrueCircle) {
  for (const double tolerance : {0.1, 0.01, 0.0001}) {
    SCOPED_TRACE(tolerance);
    const auto out = flatten("M 10 0 A 10 10 0 0 1 -10 0 A 10 10 0 0 1 10 0 Z", tolerance);
    ASSERT_EQ(out.size(), 1u);
    EXPECT_TRUE(out[0].closed);
    const auto& p = out[0].points;
    EXPECT_NE(p.front(), p.back());
    for (std::size_t i = 0; i < p.size(); ++i) {
      EXPECT_NEAR(length(p[i]), 10, 1e-9);
      const double chord_error = 10 - length((p[i] + p[(i + 1) % p.size()]) * 0.5);
      EXPECT_LE(chord_error, tolerance);
      EXPECT_GT(chord_error, tolerance / 4);
    }
    // sweep 1 turns the positive way (towards +y from +x): the first arc passes y = 10.
    EXPECT_TRUE(has_point(p, {0, 10}, 1e-9) || p[1].y > 0);
  }
}

TEST(SvgPath, ArcsTooShortForTheirChordHaveTheirRadiiScaledUp) {
  // F.6.6: radius 1 cannot span 10, so it becomes 5 about the chord's midpoint.
  const auto p = points_of("M 0 0 A 1 1 0 0 1 10 0");
  EXPECT_EQ(p.front(), (Vec2{0, 0}));
  EXPECT_EQ(p.back(), (Vec2{10, 0}));
  for (const Vec2& q : p) EXPECT_NEAR(distance(q, {5, 0}), 5, 1e-9);
  EXPECT_TRUE(has_point(p, {5, -5}, 1e-6) || p[p.size() / 2].y < 0);
  for (const Vec2& q : p) EXPECT_LE(q.y, 1e-12);
  // An ellipse scaled keeps its proportions: rx:ry = 2:1 spanning 20 along x.
  for (const Vec2& q : points_of("M 0 0 A 2 1 0 0 0 20 0")) {
    const double u = (q.x - 10) / 10, v = q.y / 5;
    EXPECT_NEAR(u * u + v * v, 1, 1e-9);
    EXPECT_GE(q.y, -1e-12);
  }
}

TEST(SvgPath, ArcsOfExtremeRadiiAreNeverAChord) {
  // Radii 1e-160 (squared past the doubles) are scaled to a semicircle of radius 5.
  const auto p = points_of("M 0 0 A 1e-160 1e-160 0 0 1 10 0");
  EXPECT_GT(p.size(), 20u);
  for (const Vec2& q : p) EXPECT_NEAR(distance(q, {5, 0}), 5, 1e-9);
  // The large arcs of ellipses 1e80 or 1e160 across go out that far (and the canvas
  // refuses points past 1e6 mm), as the one of 1e10 does, rather than becoming the chord.
  for (const char* d : {"M 0 0 A 1e80 1 0 1 1 10 0", "M 0 0 A 1e160 1e160 0 1 1 10 0", "M 0 0 A 1e10 1 0 1 1 10 0"}) {
    SCOPED_TRACE(d);
    double far = 0;
    for (const Vec2& q : points_of(d)) far = std::max(far, length(q));
    EXPECT_GT(far, 1e9);
  }
}

TEST(SvgPath, TheFlagsPickOneOfFourArcs) {
  // Radius 10 from (0, 0) to (10, 0): centres (5, +-8.66).
  const double h = std::sqrt(75.0);
  const struct {
    const char* d;
    Vec2 centre;
    bool large;
  } cases[] = {{"M 0 0 A 10 10 0 0 1 10 0", {5, h}, false}, {"M 0 0 A 10 10 0 1 1 10 0", {5, -h}, true},
               {"M 0 0 A 10 10 0 0 0 10 0", {5, -h}, false}, {"M 0 0 A 10 10 0 1 0 10 0", {5, h}, true}};
  for (const auto& c : cases) {
    SCOPED_TRACE(c.d);
    const auto p = points_of(c.d, 0.001);
    double extent = 0;
    for (const Vec2& q : p) {
      EXPECT_NEAR(distance(q, c.centre), 10, 1e-9);
      extent = std::max(extent, std::fabs(q.y));
    }
    EXPECT_NEAR(extent, c.large ? 10 + h : 10 - h, 1e-3);
  }
}

TEST(SvgPath, ArcsWithAZeroRadiusAreLinesAndArcsToTheirOwnStartAreOmitted) {
  expect_same_points(points_of("M 0 0 A 0 5 0 0 1 10 0"), {{0, 0}, {10, 0}});
  expect_same_points(points_of("M 0 0 A 5 0 0 0 1 10 0"), {{0, 0}, {10, 0}});
  expect_same_points(points_of("M 0 0 A 5 5 0 0 1 0 0 L 1 1"), {{0, 0}, {1, 1}});
  // Negative radii are their absolute values (F.6.6.1).
  expect_same_points(points_of("M 0 0 A -5 -5 0 0 1 10 0"), points_of("M 0 0 A 5 5 0 0 1 10 0"));
}

// An ellipse of centre (3, 4), radii 10 and 5, turned 30 degrees: t's point on it.
Vec2 tilted_ellipse(double t) {
  const double c = std::cos(M_PI / 6), s = std::sin(M_PI / 6), x = 10 * std::cos(t), y = 5 * std::sin(t);
  return {3 + c * x - s * y, 4 + s * x + c * y};
}

std::string tilted_arc_path(double t0, double t1, bool large) {
  const Vec2 a = tilted_ellipse(t0), b = tilted_ellipse(t1);
  char d[200];
  std::snprintf(d, sizeof d, "M %.17g %.17g A 10 5 30 %d 1 %.17g %.17g", a.x, a.y, large ? 1 : 0, b.x, b.y);
  return d;
}

TEST(SvgPath, ATurnedEllipticalArcFollowsItsEllipse) {
  for (const auto& [t0, t1] : {std::pair{0.3, 2.0}, std::pair{-1.0, 3.5}}) {
    const std::string d = tilted_arc_path(t0, t1, t1 - t0 > M_PI);
    SCOPED_TRACE(d);
    const auto p = points_of(d, 0.01);
    const Deviation dev = deviation(p, false, tilted_ellipse, t0, t1);
    EXPECT_LT(dev.vertex, 1e-9);
    EXPECT_LE(dev.chord, 0.01);
    EXPECT_LE(dev.curve, 0.01);
  }
}

TEST(SvgPath, AnArcThroughAnySkewScaleAndRotationStaysWithinToleranceOnTheCanvas) {
  SvgSyntaxError error;
  for (const char* transform : {"scale(3 0.25)", "rotate(20) skewX(50) scale(4 0.5)", "matrix(0 -2 7 0 1 1)",
                                "skewY(-60) translate(100 -50) scale(0.01)"}) {
    SCOPED_TRACE(transform);
    const auto t = parse_svg_transform(transform, error);
    ASSERT_TRUE(t);
    const double t0 = -1.0, t1 = 3.5, tolerance = 0.01;
    const auto p = points_of(tilted_arc_path(t0, t1, true), tolerance, *t);
    const Curve canvas = [&](double u) { return t->apply(tilted_ellipse(u)); };
    const Deviation dev = deviation(p, false, canvas, t0, t1);
    EXPECT_LT(dev.vertex, 1e-9);
    EXPECT_LE(dev.chord, tolerance);
    EXPECT_LE(dev.curve, tolerance);
  }
}

TEST(SvgPath, BeziersAreFlattenedOnTheCanvasThroughTheTransform) {
  const Affine t{10, 0, 5, 0.1, 0, 0};  // x stretched 10 times, y shrunk ten
  const auto p = points_of("M 0 0 C 0 50 100 50 100 0", 0.01, t);
  const Curve c = [&](double u) { return t.apply(cubic_at({0, 0}, {0, 50}, {100, 50}, {100, 0}, u)); };
  const Deviation dev = deviation(p, false, c, 0, 1);
  EXPECT_LT(dev.vertex, 1e-8);
  EXPECT_LE(dev.chord, 0.01);
  EXPECT_LE(dev.curve, 0.01);
}

TEST(SvgPath, ArcFlagsNeedNoSeparators) {
  expect_same_points(points_of("M0 0a1 1 0 0110 10"), points_of("M 0 0 a 1 1 0 0 1 10 10"));
  expect_same_points(points_of("M0,0a5,5,0,1,1,10,0"), points_of("M 0 0 a 5 5 0 1 1 10 0"));
  expect_same_points(points_of("M0 0a5 5 0 1110 0 5 5 0 00-10 0"), points_of("M0 0a5 5 0 1 1 10 0 a5 5 0 0 0 -10 0"));
  expect_same_points(points_of("M0 0A5 5 0 01.5.5"), points_of("M0 0A5 5 0 0 1 0.5 0.5"));
}

// ---------------------------------------------------------------- Inkscape's paths, by hand

TEST(SvgPath, InkscapesCurveAndArcHitTheirKeyPoints) {
  const auto out = flatten("m 10,20 c 5,-5 10,5 15,0 a 5,5 0 1 1 -15,0 z");
  ASSERT_EQ(out.size(), 1u);
  const auto& p = out[0].points;
  EXPECT_TRUE(out[0].closed);
  EXPECT_EQ(p.front(), (Vec2{10, 20}));
  EXPECT_NE(p.back(), p.front());
  EXPECT_TRUE(has_point(p, {17.5, 20}));  // the cubic at t = 1/2: (P0 + 3 P1 + 3 P2 + P3) / 8
  EXPECT_TRUE(has_point(p, {25, 20}));    // where the arc starts
  // The arc's radius 5 cannot span 15: a half circle of radius 7.5 about (17.5, 20), through
  // (17.5, 27.5) as sweep 1 turns from +x towards +y.
  double lowest = 0;
  for (const Vec2& q : p)
    if (q.x >= 10 && q.y >= 20) lowest = std::max(lowest, q.y);
  EXPECT_NEAR(lowest, 27.5, 0.01);
  EXPECT_EQ(out[0].offsets.front(), 0u);
  EXPECT_EQ(out[0].offsets.back(), 25u);  // the arc's 'a'
}

TEST(SvgPath, InkscapesRectanglesAndSmoothQuadraticsHitTheirKeyPoints) {
  const auto rect = flatten("M 50,50 H 80 V 70 H 50 Z");
  expect_same_points(rect[0].points, {{50, 50}, {80, 50}, {80, 70}, {50, 70}});
  EXPECT_TRUE(rect[0].closed);
  const auto q = points_of("m 100,100 q 10,-20 20,0 t 20,0");
  EXPECT_TRUE(has_point(q, {110, 90}));   // the quadratic at t = 1/2
  EXPECT_TRUE(has_point(q, {120, 100}));
  EXPECT_TRUE(has_point(q, {130, 110}));  // the reflected one at t = 1/2
  EXPECT_EQ(q.back(), (Vec2{140, 100}));
  // Inkscape's ellipse tool writes a full ellipse as two arcs with repeated parameters.
  const auto e = flatten("m 40,30 a 20,10 0 0 1 -20,10 20,10 0 0 1 -20,-10 20,10 0 0 1 20,-10 20,10 0 0 1 20,10 z");
  ASSERT_EQ(e.size(), 1u);
  for (const Vec2& v : e[0].points) {
    const double u = (v.x - 20) / 20, w = (v.y - 30) / 10;
    EXPECT_NEAR(u * u + w * w, 1, 1e-9);
  }
  EXPECT_TRUE(has_point(e[0].points, {20, 40}));
  EXPECT_TRUE(has_point(e[0].points, {0, 30}));
  EXPECT_TRUE(has_point(e[0].points, {20, 20}));
}

TEST(SvgPath, BoundingBoxesAgreeWithInkscapes) {
  // x, y, width, height as `inkscape t.svg --query-all` (Inkscape 1.2.2, lib2geom inside)
  // printed them for each path drawn with no stroke; its figures have 6 digits.
  const struct {
    const char* d;
    double x, y, w, h;
  } cases[] = {
      {"m 10,20 c 5,-5 10,5 15,0 a 5,5 0 1 1 -15,0 z", 10, 18.5566, 15, 8.94338},
      {"M 0 0 A 10 5 30 1 1 20 10", 0, -2.43481, 20.1319, 12.4348},
      {"M0 0a5 5 0 1110 0 5 5 0 00-10 0", 0, -5, 10, 5},
      {"m 100,100 q 10,-20 20,0 t 20,0 t 20,0", 100, 90, 60, 20},
      {"M 0 0 C 0 10 10 10 10 0 S 20 -10 20 0 s 5 5 10 0", 0, -7.5, 30, 15},
      {"m 40,30 a 20,10 0 0 1 -20,10 20,10 0 0 1 -20,-10 20,10 0 0 1 20,-10 20,10 0 0 1 20,10 z", 0, 20, 40, 20},
      {"M 5 5 A 1 2 45 0 0 30 40 L 50 0 A 30 10 -20 1 0 5 5 Z", -16.1573, -17.1428, 77.871, 73.3001},
      {"M 0 0 h 10 v 10 H 0 V 5 l 3 -2 Q 5 30 8 2 T 20 20", 0, -8.59459, 20, 28.5946},
  };
  for (const auto& c : cases) {
    SCOPED_TRACE(c.d);
    Box2 box;
    for (const SvgSubpath& s : flatten(c.d, 1e-5))
      for (const Vec2& p : s.points) box.add(p);
    const double eps = 1e-4 * std::max(1.0, std::max(c.w, c.h));
    EXPECT_NEAR(box.lo.x, c.x, eps);
    EXPECT_NEAR(box.lo.y, c.y, eps);
    EXPECT_NEAR(box.size().x, c.w, eps);
    EXPECT_NEAR(box.size().y, c.h, eps);
  }
}

// ---------------------------------------------------------------- errors

struct ErrorCase {
  const char* d;
  std::size_t offset;
  const char* message;
};

TEST(SvgPath, ErrorsNameTheOffendingCommandOrNumberAndItsOffset) {
  const ErrorCase cases[] = {
      {"M 0 0 X 1", 6, "path command 'X' is not an SVG command"},
      {"M 0 0 L 1 1 \xff", 12, "path command '\\xff' is not an SVG command"},
      {"M 0 0 L 1 1 \xc3\xa9", 12, "path command '\xc3\xa9' is not an SVG command"},  // U+00E9, whole
      {"M0 0 A 1 1 0 2 1 3 3", 13, "arc flag must be 0 or 1"},
      {"M0 0 a1 1 0 1-1 3 3", 13, "arc flag must be 0 or 1"},
      {"M0 0 A 1 1 0 1", 5, "'A' needs 7 numbers, found 4"},
      {"M 0 0 L 10", 6, "'L' needs 2 numbers, found 1"},
      {"M 0 0 L 10 20 30", 14, "'L' needs 2 numbers, found 1"},
      {"M 1 2 3", 6, "'M' needs 2 numbers, found 1"},
      {"M 0 0 c 1 2 3 4 5 z", 6, "'c' needs 6 numbers, found 5"},
      {"M 0 0 H", 6, "'H' needs 1 number, found 0"},
      {"M 1e999 0", 2, "a number is too large (1e999)"},
      {"M 0 0 L 5 -1e999", 10, "a number is too large (-1e999)"},
      {"L 1 2", 0, "path data must begin with 'M' or 'm', not 'L'"},
      {"  10 20", 2, "expected a path command before the number"},
      {"M 0 0 Z 5", 8, "'Z' takes no numbers"},
      {"M 0 0 L 1 1 .", 12, "'.' does not start a number"},
      {"M 0 0 L 1,,2", 10, "'L' needs 2 numbers, found 1, then ',', which does not start a number"},
      {"M 0 0 L NaN 5", 8, "'L' needs 2 numbers, found 0, then 'N', which does not start a number"},
      {"M 0 0 L --5 1", 8, "'L' needs 2 numbers, found 0, then '-', which does not start a number"},
      {"M 0 0 L 1 \xc3\xa9", 10, "'L' needs 2 numbers, found 1, then '\xc3\xa9', which does not start a number"},
      {"m 1e308 0 l 1e308 0", 10, "the path's coordinates are too large for the canvas"},
  };
  for (const ErrorCase& c : cases) {
    SCOPED_TRACE(c.d);
    const SvgSyntaxError e = failure(c.d);
    EXPECT_EQ(e.offset, c.offset);
    EXPECT_EQ(e.message, c.message);
  }
}

TEST(SvgPath, ATransformThatOverflowsIsAnError) {
  const SvgSyntaxError e = failure("M 0 0 L 1e300 0", 0, Affine{1e10, 0, 0, 1, 0, 0});
  EXPECT_EQ(e.offset, 6u);
  EXPECT_EQ(e.message, "the path's coordinates are too large for the canvas");
}

// ---------------------------------------------------------------- budget

TEST(SvgPath, PastTheBudgetIsAnErrorNotACut) {
  std::vector<SvgSubpath> out;
  SvgSyntaxError error;
  EXPECT_TRUE(flatten_svg_path("M 0 0 L 1 0 L 2 0", {}, {0.01, 3}, out, error));
  EXPECT_FALSE(flatten_svg_path("M 0 0 L 1 0 L 2 0 M 5 5 L 6 6", {}, {0.01, 3}, out, error));
  EXPECT_EQ(error.offset, 18u);
  EXPECT_EQ(error.message, "the path flattens to more than 3 points");
  // A circle needs more points than 20 at this tolerance: refused, not cut short.
  EXPECT_FALSE(flatten_svg_path("M 10 0 A 10 10 0 0 1 -10 0 A 10 10 0 0 1 10 0 Z", {}, {0.001, 20}, out, error));
  EXPECT_EQ(error.message, "the path flattens to more than 20 points");
  EXPECT_EQ(error.offset, 7u);
}

TEST(SvgPath, DroppedPointsDoNotCountAgainstTheBudget) {
  std::vector<SvgSubpath> out;
  SvgSyntaxError error;
  EXPECT_TRUE(flatten_svg_path("M 9 9 M 0 0 L 0 0 L 1 0 L 1 0 L 0 0 Z", {}, {0.01, 2}, out, error)) << error.message;
}

TEST(SvgPath, AMillionTinyArcsStopAtTheBudgetQuickly) {
  std::string d = "M 0 0";
  for (int i = 0; i < 1000000; ++i) d += i % 2 ? "a1 1 0 0 1 1 0" : "a1 1 0 0 1-1 0";
  const auto start = std::chrono::steady_clock::now();
  const SvgSyntaxError e = failure(d, 100000);
  EXPECT_EQ(e.message, "the path flattens to more than 100000 points");
  EXPECT_LT(std::chrono::steady_clock::now() - start, std::chrono::seconds(5));
}

TEST(SvgPath, AHopelessToleranceIsRaisedToWhatADoubleCanHold) {
  // A huge arc and a huge cubic at a tolerance of 1e-300, with no budget: bounded work.
  for (const char* d : {"M 0 0 A 1e300 1e300 0 0 1 1e300 1e300", "M 0 0 A 1e6 1e6 0 1 1 1 0",
                        "M 0 0 C 1e6 1e6 -1e6 1e6 1 0", "M 0 0 Q 1e300 1e300 1e300 0",
                        "M 0 0 C 1e160 1e160 -1e160 1e160 1 0"}) {
    SCOPED_TRACE(d);
    std::vector<SvgSubpath> out;
    SvgSyntaxError error;
    const auto start = std::chrono::steady_clock::now();
    const bool ok = flatten_svg_path(d, {}, {1e-300, 0}, out, error);
    EXPECT_LT(std::chrono::steady_clock::now() - start, std::chrono::seconds(2));
    std::size_t points = 0;
    for (const auto& s : out) points += s.points.size();
    if (ok) {
      EXPECT_LT(points, 50000u);  // about 1e4 at the relative floor; 2^18 if subdivision ran to its depth
    }
  }
}

TEST(SvgPath, CurvesTooSmallForTheirPlaceCostNoWorkWithoutPoints) {
  // At 1e15 a double cannot tell points 1e5 apart from one (same_point), so these curves
  // flatten to nothing new: each must cost a step or two, not thousands (it took 48 s).
  for (const char* curve : {"a1e5 1e5 0 0 1 1e5 0a1e5 1e5 0 0 1 -1e5 0", "c1e5 1e5 -1e5 1e5 1 0c1e5 1e5 -1e5 1e5 -1 0"}) {
    std::string d = "M 1e15 1e15";
    for (int i = 0; i < 50000; ++i) d += curve;
    const auto start = std::chrono::steady_clock::now();
    std::vector<SvgSubpath> out;
    SvgSyntaxError error;
    flatten_svg_path(d, {}, {1e-300, 100000}, out, error);
    EXPECT_LT(std::chrono::steady_clock::now() - start, std::chrono::seconds(1)) << curve;
  }
}

TEST(SvgPath, TheSameDataGivesTheSamePoints) {
  const char* d = "m 10,20 c 5,-5 10,5 15,0 a 5,5 0 1 1 -15,0 z";
  const auto a = flatten(d, 0.003, {2, 1, -1, 3, 5, 5}), b = flatten(d, 0.003, {2, 1, -1, 3, 5, 5});
  ASSERT_EQ(a.size(), b.size());
  EXPECT_EQ(a[0].points, b[0].points);
}

}  // namespace
}  // namespace orchid

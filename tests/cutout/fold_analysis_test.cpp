// Rules of the fold analysis, from the sculpture paper's figures and shapes of our own.
#include "cutout/fold_analysis.h"

#include <gtest/gtest.h>

#include <cmath>

#include "geometry/polyline.h"
#include "preprocess/outline.h"
#include "shapes.h"

namespace orchid {
namespace {

FoldAnalysis analyze(const std::vector<Vec2>& outline, double spacing, Vec2 head = {0, 0}) {
  auto prepared = prepare_outline(outline, spacing);
  EXPECT_TRUE(std::holds_alternative<PreparedOutline>(prepared));
  return analyze_folds(std::get<PreparedOutline>(prepared).ring, head);
}

std::size_t count_kind(const FoldAnalysis& a, FoldAxis::Kind kind) {
  return static_cast<std::size_t>(std::count_if(a.axes.begin(), a.axes.end(), [&](const FoldAxis& x) { return x.kind == kind; }));
}

std::vector<Vec2> polar(std::size_t n, double (*r)(double)) {
  std::vector<Vec2> out;
  for (std::size_t i = 0; i < n; ++i) {
    const double t = 2 * M_PI * static_cast<double>(i) / static_cast<double>(n);
    out.push_back({r(t) * std::cos(t), r(t) * std::sin(t)});
  }
  return out;
}

TEST(Classify, CountsSilhouetteEdgesAsTeddyDoes) {
  // A rectangle's boundary-only triangulation: the four corner triangles have two
  // silhouette edges, the rest one (Fig. 8).
  const FoldAnalysis a = analyze_folds(test::rectangle(4, 1), {0, 0});
  ASSERT_EQ(a.mesh.triangles.size(), 2u);
  EXPECT_EQ(a.classes[0], TriangleClass::Terminal);
  EXPECT_EQ(a.classes[1], TriangleClass::Terminal);
}

TEST(FoldAxes, GivesATrefoilOneAxisAtTheBaseOfEachLobe) {
  const FoldAnalysis a = analyze(polar(120, [](double t) { return 12 + 8 * std::cos(3 * t); }), 1.0);
  ASSERT_EQ(a.axes.size(), 3u);
  EXPECT_EQ(count_kind(a, FoldAxis::Kind::JunctionTerminal), 3u);
  for (const FoldAxis& axis : a.axes) {
    // The lobes' bases are the concavities, at radius 4 from the centre.
    EXPECT_NEAR(length(axis.from), 4, 0.5);
    EXPECT_NEAR(length(axis.to), 4, 0.5);
  }
}

TEST(FoldAxes, GivesAStarAnAxisAcrossEachPointAndNoneInsideItsBody) {
  std::vector<Vec2> star;
  for (int i = 0; i < 10; ++i) {
    const double r = i % 2 ? 8 : 20, t = M_PI / 2 + M_PI * i / 5;
    star.push_back({r * std::cos(t), r * std::sin(t)});
  }
  const FoldAnalysis a = analyze(star, 1.0);
  EXPECT_EQ(a.axes.size(), 5u);
  for (const FoldAxis& axis : a.axes) {
    EXPECT_NEAR(length(axis.from), 8, 1e-6);  // from reflex corner to reflex corner
    EXPECT_NEAR(length(axis.to), 8, 1e-6);
  }
}

TEST(FoldAxes, FindsNoSpuriousAxisAtTheCornersOfARectangleOrAHexagon) {
  // Right-angled corners stand exactly on the semicircle of their diagonal: they must be
  // pruned, leaving no concavity and so the default axis of Fig. 10.
  for (const auto& outline : {test::rectangle(30, 8, {-15, -4}), test::circle(6, 15), test::rectangle(20, 20, {-10, -10})}) {
    const FoldAnalysis a = analyze(outline, 0.7);
    ASSERT_EQ(a.axes.size(), 1u);
    EXPECT_EQ(a.axes[0].kind, FoldAxis::Kind::Default);
  }
}

TEST(FoldAxes, FoldsAThumbAtItsBase) {
  const std::vector<Vec2> mitten{{0, 0},    {6, -0.5},   {11, 0.5},  {13, 5},    {13.5, 12}, {13, 20},  {11, 26},
                                 {7, 29},   {2, 29.5},   {-3, 28},   {-6, 24},   {-7, 18},   {-7.5, 14}, {-10, 16.5},
                                 {-14, 18.5}, {-17, 17.5}, {-17.5, 14.5}, {-15, 10.5}, {-11, 6}, {-8, 2.5}, {-4, 0.5}};
  const FoldAnalysis a = analyze(mitten, 0.8);
  ASSERT_EQ(a.axes.size(), 1u);
  // One end at the notch between thumb and palm, the other across the thumb's base.
  const Vec2 notch{-7.5, 14};
  const double to_notch = std::min(distance(a.axes[0].from, notch), distance(a.axes[0].to, notch));
  EXPECT_LT(to_notch, 1.0);
}

// Beyond the paper: narrowings with no junction between facing concavities.
TEST(FoldAxes, FindsTheWaistOfAPeanut) {
  const FoldAnalysis a = analyze(polar(240, [](double t) { return 10 * (1 + 0.7 * std::cos(2 * t)); }), 0.6);
  ASSERT_EQ(a.axes.size(), 1u);
  EXPECT_EQ(a.axes[0].kind, FoldAxis::Kind::Narrowing);
  const Vec2 mid = (a.axes[0].from + a.axes[0].to) * 0.5;
  EXPECT_LT(std::fabs(mid.x), 1.0);  // across the waist, at x = 0
}

TEST(FoldAxes, FindsTheWaistOfAnHourglass) {
  const std::vector<Vec2> hourglass{{-10, -15}, {10, -15}, {2, 0}, {10, 15}, {-10, 15}, {-2, 0}};
  const FoldAnalysis a = analyze(hourglass, 0.8);
  ASSERT_GE(a.axes.size(), 1u);
  bool waist = false;
  for (const FoldAxis& axis : a.axes) waist |= std::fabs(axis.from.y) < 1 && std::fabs(axis.to.y) < 1;
  EXPECT_TRUE(waist);
}

TEST(FoldAxes, FindsTheNeckOfADumbbellOnce) {
  const FoldAnalysis a = analyze(test::dumbbell(0.25), 0.7);
  ASSERT_EQ(a.axes.size(), 1u);
  EXPECT_LT(std::fabs(a.axes[0].from.x), 6.0);  // inside the neck, |x| < 15 - 10 + 1
  EXPECT_LT(distance(a.axes[0].from, a.axes[0].to), 4.5);
}

TEST(FoldAxes, FindsTheNeckOfAnSShape) {
  // Two lobes of an S (a zigzag) joined by a narrow stroke through the origin: the
  // narrowing is where it would fold.
  std::vector<Vec2> shape{{-2, -2}, {8, -18}, {18, -10}, {8, -2}, {2, 2}, {-8, 18}, {-18, 10}, {-8, 2}};
  const FoldAnalysis a = analyze(shape, 0.6);
  bool neck = false;
  for (const FoldAxis& axis : a.axes) neck |= length((axis.from + axis.to) * 0.5) < 2.5;
  EXPECT_TRUE(neck);
}

TEST(FoldAxes, GivesEachArmOfAUAnAxisAtTheInnerCorner) {
  // Section 6.3's U: concavities but, after pruning, no junction.
  const std::vector<Vec2> u{{-10, -10}, {10, -10}, {10, 10}, {5, 10}, {5, -5}, {-5, -5}, {-5, 10}, {-10, 10}};
  const FoldAnalysis a = analyze(u, 0.6);
  ASSERT_EQ(a.axes.size(), 2u);
  for (const FoldAxis& axis : a.axes) {
    const bool at_inner_corner = distance(axis.from, {-5, -5}) < 1e-9 || distance(axis.to, {-5, -5}) < 1e-9 ||
                                 distance(axis.from, {5, -5}) < 1e-9 || distance(axis.to, {5, -5}) < 1e-9;
    EXPECT_TRUE(at_inner_corner);
  }
}

TEST(FoldAxes, PutsAJunctionJunctionAxisAcrossTheCorridorOfAnH) {
  // Fig. 11(c): two junctions (where the bar meets each upright) joined by a corridor.
  const std::vector<Vec2> h{{-12, -15}, {-8, -15}, {-8, -2}, {8, -2}, {8, -15}, {12, -15},
                            {12, 15},   {8, 15},   {8, 2},   {-8, 2}, {-8, 15}, {-12, 15}};
  const FoldAnalysis a = analyze(h, 0.7);
  ASSERT_EQ(count_kind(a, FoldAxis::Kind::JunctionJunction), 1u);
  ASSERT_EQ(count_kind(a, FoldAxis::Kind::JunctionTerminal), 4u);  // the four arms
  for (const FoldAxis& axis : a.axes)
    if (axis.kind == FoldAxis::Kind::JunctionJunction) {
      EXPECT_LE(std::fabs(axis.from.x), 8.0 + 1e-9);  // across the corridor
      EXPECT_NEAR(distance(axis.from, axis.to), 4.0, 1e-9);
    }
}

TEST(FoldableAreas, SplitTheSheetInTwoAtEachAxis) {
  const FoldAnalysis a = analyze(polar(120, [](double t) { return 12 + 8 * std::cos(3 * t); }), 1.0);
  ASSERT_EQ(a.areas.size(), 2 * a.axes.size());
  double total = 0;
  for (const Triangle& t : a.mesh.triangles)
    total += 0.5 * cross(a.mesh.vertices[t[1]] - a.mesh.vertices[t[0]], a.mesh.vertices[t[2]] - a.mesh.vertices[t[0]]);
  for (std::size_t i = 0; i < a.areas.size(); i += 2) {
    EXPECT_EQ(a.areas[i].axis, a.areas[i + 1].axis);
    EXPECT_NEAR(a.areas[i].area + a.areas[i + 1].area, total, 1e-9 * total);
    EXPECT_EQ(a.areas[i].triangles + a.areas[i + 1].triangles, a.mesh.triangles.size());
  }
}

TEST(FoldableAreas, NestALobeInsideTheRestOfTheSheet) {
  const FoldAnalysis a = analyze(polar(120, [](double t) { return 12 + 8 * std::cos(3 * t); }), 1.0);
  // Each lobe (a small side) sits inside the large side of another lobe's axis.
  int nested = 0;
  for (const FoldableArea& area : a.areas)
    if (area.parent >= 0) {
      ++nested;
      EXPECT_GT(a.areas[static_cast<std::size_t>(area.parent)].area, area.area);
    }
  EXPECT_GE(nested, 3);
}

TEST(PickArea, ChoosesTheSmallestAreaUnderThePoint) {
  const FoldAnalysis a = analyze(polar(120, [](double t) { return 12 + 8 * std::cos(3 * t); }), 1.0);
  const int lobe = pick_area(a, {17, 0});  // near the tip of the lobe on +x
  ASSERT_GE(lobe, 0);
  for (const FoldableArea& other : a.areas)
    if (point_in_ring(area_perimeter(a, other), {17, 0})) {
      EXPECT_LE(a.areas[static_cast<std::size_t>(lobe)].area, other.area);
    }
  EXPECT_EQ(pick_area(a, {100, 100}), -1);
}

TEST(DefaultAxis, IsOrthogonalToTheDirectionOfTheFarthestPoint) {
  // A blade pointing up from the head: the default axis runs across it (Fig. 10).
  const FoldAnalysis a = analyze({{-2, 1}, {2, 1}, {2, 30}, {0, 40}, {-2, 30}}, 1.0, {0, 0});
  ASSERT_EQ(a.axes.size(), 1u);
  ASSERT_EQ(a.axes[0].kind, FoldAxis::Kind::Default);
  EXPECT_NEAR(a.axes[0].from.y, a.axes[0].to.y, 1e-9);
  EXPECT_NEAR(a.axes[0].from.y, 1, 1e-9);  // through the point nearest the head
  ASSERT_EQ(a.areas.size(), 1u);
}

}  // namespace
}  // namespace orchid

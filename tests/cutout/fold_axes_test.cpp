// Rules of the fold axes along the chains (sculpture paper section 6.2, Fig. 11 b, c)
// and of necks, beyond the paper, from the paper's figures and shapes of our own.
#include "cutout/fold_axes.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstring>

#include "cutout_shapes.h"
#include "shapes.h"

namespace orchid {
namespace {

using test::analyze;
using test::count_kind;

TEST(FoldAxes, GivesATrefoilOneAxisAtTheBaseOfEachLobe) {
  const FoldAnalysis a = analyze(test::trefoil(), 1.0);
  ASSERT_EQ(a.axes.size(), 3u);
  EXPECT_EQ(count_kind(a.axes, FoldAxis::Kind::JunctionTerminal), 3u);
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

TEST(FoldAxes, PutsAJunctionJunctionAxisAcrossTheCorridorOfAnH) {
  // Fig. 11(c): two junctions (where the bar meets each upright) joined by a corridor.
  const FoldAnalysis a = analyze(test::h_shape(), 0.7);
  ASSERT_EQ(count_kind(a.axes, FoldAxis::Kind::JunctionJunction), 1u);
  ASSERT_EQ(count_kind(a.axes, FoldAxis::Kind::JunctionTerminal), 4u);  // the four arms
  for (const FoldAxis& axis : a.axes)
    if (axis.kind == FoldAxis::Kind::JunctionJunction) {
      EXPECT_LE(std::fabs(axis.from.x), 8.0 + 1e-9);  // across the corridor
      EXPECT_NEAR(distance(axis.from, axis.to), 4.0, 1e-9);
    }
}

TEST(FoldAxes, PutsEachJunctionTerminalAxisOnTheFirstEdgeOfItsChain) {
  const std::vector<Vec2> ring = test::prepared(test::h_shape(), 0.7);
  const TeddyTriangulation t = teddy_triangulation(ring);
  const std::vector<FoldChain> chains = fold_chains(t, triangle_dual(t.mesh));
  AxisList axes(ring);
  add_junction_axes(t, chains, axes);
  ASSERT_EQ(axes.axes().size(), 5u);
  for (const FoldAxis& axis : axes.axes()) {
    if (axis.kind != FoldAxis::Kind::JunctionTerminal) continue;
    bool first_edge = false;
    for (const FoldChain& c : chains) first_edge |= c.edges.front() == std::pair{axis.a, axis.b};
    EXPECT_TRUE(first_edge);
    EXPECT_EQ(axis.from, ring[axis.a]);
    EXPECT_EQ(axis.to, ring[axis.b]);
  }
}

// Beyond the paper: narrowings with no junction between facing concavities.
TEST(FoldAxes, FindsTheWaistOfAPeanut) {
  const FoldAnalysis a = analyze(test::polar(240, [](double t) { return 10 * (1 + 0.7 * std::cos(2 * t)); }), 0.6);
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

// A made-up corridor: ring vertex i at (i, -w_i / 2) below and its partner at (i, w_i / 2)
// above, and one chain crossing from each to its partner, so its widths are `w`.
struct Corridor {
  std::vector<Vec2> ring;
  std::vector<FoldChain> chains;
};

Corridor corridor(const std::vector<double>& w) {
  Corridor c;
  const std::size_t m = w.size();
  c.ring.resize(2 * m);
  FoldChain chain;
  for (std::size_t i = 0; i < m; ++i) {
    c.ring[i] = {static_cast<double>(i), -w[i] / 2};
    c.ring[2 * m - 1 - i] = {static_cast<double>(i), w[i] / 2};
    chain.edges.push_back({static_cast<std::uint32_t>(i), static_cast<std::uint32_t>(2 * m - 1 - i)});
  }
  c.chains.push_back(chain);
  return c;
}

TEST(NeckAxes, FindOneNeckInEachBasinBetweenWidePlaces) {
  const Corridor c = corridor({4, 2, 1, 2, 4, 4, 4, 2, 1.2, 2, 4});
  AxisList axes(c.ring);
  add_neck_axes(c.ring, c.chains, axes);
  ASSERT_EQ(axes.axes().size(), 2u);
  EXPECT_EQ(axes.axes()[0].kind, FoldAxis::Kind::Narrowing);
  EXPECT_EQ(axes.axes()[0].a, 2u);
  EXPECT_EQ(axes.axes()[1].a, 8u);
}

TEST(NeckAxes, KeepOnlyTheNarrowestOfOneBasin) {
  // 1.2 and 1 with only 1.5 between them: one basin, whose narrowest is 1.
  const Corridor c = corridor({4, 1.2, 1.5, 1, 4});
  AxisList axes(c.ring);
  add_neck_axes(c.ring, c.chains, axes);
  ASSERT_EQ(axes.axes().size(), 1u);
  EXPECT_EQ(axes.axes()[0].a, 3u);
}

TEST(NeckAxes, NeedTheSheetOneAndAHalfTimesWiderOnBothSides) {
  const Corridor c = corridor({4, 2, 1, 1.4, 1.4});
  AxisList axes(c.ring);
  add_neck_axes(c.ring, c.chains, axes);
  EXPECT_TRUE(axes.empty());
}

TEST(AxisList, DropsAnAxisWhoseEndsAreBothNearAnothersEitherWayRound) {
  const std::vector<Vec2> ring = test::circle(40, 10);  // mean edge about 1.57
  AxisList axes(ring);
  axes.add(FoldAxis::Kind::Narrowing, {0, 20});
  axes.add(FoldAxis::Kind::JunctionTerminal, {1, 21});  // both ends an edge away
  axes.add(FoldAxis::Kind::JunctionTerminal, {19, 1});  // the same, turned round
  axes.add(FoldAxis::Kind::JunctionTerminal, {0, 10});  // one end shared, the other far
  ASSERT_EQ(axes.axes().size(), 2u);
  EXPECT_EQ(axes.axes()[0].kind, FoldAxis::Kind::Narrowing);
  EXPECT_EQ(axes.axes()[1].a, 0u);
  EXPECT_EQ(axes.axes()[1].b, 10u);
  EXPECT_EQ(axes.axes()[1].to, ring[10]);
}

TEST(AxisKindName, NamesEveryKindAsTheAnalysisJsonDoes) {
  EXPECT_STREQ(axis_kind_name(FoldAxis::Kind::JunctionTerminal), "junction-terminal");
  EXPECT_STREQ(axis_kind_name(FoldAxis::Kind::JunctionJunction), "junction-junction");
  EXPECT_STREQ(axis_kind_name(FoldAxis::Kind::Narrowing), "narrowing");
  EXPECT_STREQ(axis_kind_name(FoldAxis::Kind::Default), "default");
  EXPECT_STREQ(axis_kind_name(FoldAxis::Kind::Crease), "crease");
}

}  // namespace
}  // namespace orchid

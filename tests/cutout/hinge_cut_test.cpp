// Hinge lines cut to a cutout: clipped to the outline, cut where they meet it and one
// another, divided at about the spacing.
#include "cutout/hinge_cut.h"

#include <gtest/gtest.h>

#include <map>

#include "geometry/polyline.h"
#include "preprocess/outline.h"
#include "shapes.h"

namespace orchid {
namespace {

std::vector<Vec2> prepared(const std::vector<Vec2>& input, double spacing) {
  return std::get<PreparedOutline>(prepare_outline(input, spacing)).ring;
}

Vec2 at(const std::vector<Vec2>& ring, const HingeCut& cut, std::uint32_t v) {
  return v < ring.size() ? ring[v] : cut.points[v - ring.size()];
}

TEST(HingeCut, ClipsALineAcrossThePartToItsStretchInsideEndingOnRingEdges) {
  const auto ring = prepared(test::rectangle(20, 10), 0.5);
  const HingeCut cut = cut_hinges(ring, {{{11.3, -2}, {11.3, 12}}}, 0.5);
  ASSERT_EQ(cut.pieces.size(), 1u);
  EXPECT_NEAR(distance(cut.pieces[0].a, cut.pieces[0].b), 10, 1e-9);  // from the bottom edge to the top
  EXPECT_EQ(cut.segments.size(), 20u);                                 // 10 mm in steps of 0.5
  std::size_t on_edges = 0;
  for (std::size_t k = 0; k < cut.points.size(); ++k) {
    EXPECT_NEAR(cut.points[k].x, 11.3, 1e-12);
    on_edges += cut.on_edge[k] != HingeCut::kInside;
  }
  EXPECT_EQ(on_edges, 2u);  // its two ends, out of the ring's numbering
  const std::vector<std::uint32_t> loop = outline_loop(ring, cut);
  EXPECT_EQ(loop.size(), ring.size() + 2);
  // The loop still walks the outline counter-clockwise.
  std::vector<Vec2> walked;
  for (std::uint32_t v : loop) walked.push_back(at(ring, cut, v));
  EXPECT_NEAR(signed_area(walked), 200, 1e-9);
}

TEST(HingeCut, UsesRingVerticesWhereAHingeEndsOnThem) {
  const auto ring = prepared(test::rectangle(20, 10), 0.5);
  // x = 10 is a ring vertex on both long edges (every 0.5 mm).
  const HingeCut cut = cut_hinges(ring, {{{10, -5}, {10, 15}}}, 0.5);
  ASSERT_FALSE(cut.segments.empty());
  for (std::uint32_t e : cut.on_edge) EXPECT_EQ(e, HingeCut::kInside);
  EXPECT_LT(cut.segments.front()[0], ring.size());
  EXPECT_LT(cut.segments.back()[1], ring.size());
}

TEST(HingeCut, CutsAPolylineAndCrossingHingesAtSharedPoints) {
  const auto ring = prepared(test::rectangle(20, 10), 0.5);
  // A bent hinge (two segments) and a straight one crossing its second segment.
  const HingeCut cut = cut_hinges(ring, {{{5, -1}, {8, 5}, {12, 11}}, {{0, 8}, {20, 8}}}, 0.5);
  std::map<std::uint32_t, int> degree;
  for (const auto& [u, v] : cut.segments) ++degree[u], ++degree[v];
  int crossings = 0;
  for (const auto& [v, d] : degree) crossings += d == 4;
  EXPECT_EQ(crossings, 1);  // where the two meet: four hinge edges at one point
  // Every segment lies inside the part and is at most about a spacing long.
  for (const auto& [u, v] : cut.segments) {
    EXPECT_TRUE(point_in_ring(ring, (at(ring, cut, u) + at(ring, cut, v)) * 0.5));
    EXPECT_LT(distance(at(ring, cut, u), at(ring, cut, v)), 0.76);
  }
}

TEST(HingeCut, KeepsOnlyTheStretchesInsideAConcavePart) {
  // A U: a line across both arms is two stretches.
  const auto ring = prepared({{0, 0}, {10, 0}, {10, 10}, {7, 10}, {7, 3}, {3, 3}, {3, 10}, {0, 10}}, 0.5);
  const HingeCut cut = cut_hinges(ring, {{{-1, 6}, {11, 6}}}, 0.5);
  EXPECT_EQ(cut.pieces.size(), 2u);
  EXPECT_TRUE(cut_hinges(ring, {{{4, 5}, {6, 8}}}, 0.5).segments.empty());  // in the gap between the arms
}

TEST(HingeCut, StopsPastItsBudgetOfCrossingsSoThePartIsMeshedWithoutHinges) {
  const auto ring = prepared(test::rectangle(20, 10), 0.5);
  // Three lines crossing one another at three places.
  const std::vector<std::vector<Vec2>> lines{{{2, -1}, {18, 11}}, {{2, 11}, {18, -1}}, {{-1, 4}, {21, 6}}};
  EXPECT_FALSE(cut_hinges(ring, lines, 0.5).too_many_crossings);
  EXPECT_FALSE(cut_hinges(ring, lines, 0.5, 3).too_many_crossings);
  EXPECT_TRUE(cut_hinges(ring, lines, 0.5, 2).too_many_crossings);
}

}  // namespace
}  // namespace orchid

// Rules of the foldable areas (sculpture paper Fig. 11 e): the two sides of each axis,
// their nesting, and the smallest-on-top pick.
#include "cutout/foldable_areas.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "cgal/triangulate.h"
#include "cutout_shapes.h"
#include "geometry/polyline.h"
#include "geometry/ring_index.h"
#include "shapes.h"

namespace orchid {
namespace {

using test::analyze;

FoldAxis axis_between(const std::vector<Vec2>& ring, std::uint32_t a, std::uint32_t b) {
  FoldAxis axis;
  axis.kind = FoldAxis::Kind::JunctionTerminal;
  axis.a = a, axis.b = b, axis.from = ring[a], axis.to = ring[b];
  return axis;
}

TEST(FoldableAreas, SplitTheSheetInTwoAtEachAxis) {
  const FoldAnalysis a = analyze(test::trefoil(), 1.0);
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
  const FoldAnalysis a = analyze(test::trefoil(), 1.0);
  // Each lobe (a small side) sits inside the large side of another lobe's axis.
  int nested = 0;
  for (const FoldableArea& area : a.areas)
    if (area.parent >= 0) {
      ++nested;
      EXPECT_GT(a.areas[static_cast<std::size_t>(area.parent)].area, area.area);
    }
  EXPECT_GE(nested, 3);
}

TEST(FoldableAreas, AreTheStretchesOfTheRingFromEachEndOfTheAxisRoundToTheOther) {
  // A regular octagon folded along its diameter 0-4 and across the corner at 2.
  const std::vector<Vec2> ring = test::circle(8, 1);
  const std::vector<FoldableArea> areas = foldable_areas(ring, {axis_between(ring, 0, 4), axis_between(ring, 1, 3)});
  ASSERT_EQ(areas.size(), 4u);
  const std::uint32_t begins[] = {0, 4, 1, 3}, ends[] = {4, 0, 3, 1};
  const std::size_t triangles[] = {3, 3, 1, 5};
  for (std::size_t i = 0; i < 4; ++i) {
    EXPECT_EQ(areas[i].axis, static_cast<int>(i / 2));
    EXPECT_EQ(areas[i].ring_begin, begins[i]);
    EXPECT_EQ(areas[i].ring_end, ends[i]);
    EXPECT_EQ(areas[i].triangles, triangles[i]);
    EXPECT_NEAR(areas[i].area, signed_area(area_perimeter(ring, areas[i])), 1e-12);
    EXPECT_FALSE(areas[i].whole);
  }
  EXPECT_NEAR(areas[0].area, 0.5 * signed_area(ring), 1e-12);
}

TEST(FoldableAreas, TakeAsParentTheSmallestLargerAreaHoldingThem) {
  const std::vector<Vec2> ring = test::circle(8, 1);
  const std::vector<FoldableArea> areas = foldable_areas(ring, {axis_between(ring, 0, 4), axis_between(ring, 1, 3)});
  EXPECT_EQ(areas[0].parent, -1);  // the larger side of 1-3 holds 0 and 4 but runs from 4 to 0
  EXPECT_EQ(areas[1].parent, 3);   // the other half lies in the side 3 round to 1
  EXPECT_EQ(areas[2].parent, 0);   // the corner at 2 lies in the half 0 round to 4
  EXPECT_EQ(areas[3].parent, -1);  // the largest
}

TEST(WholePart, IsEveryTriangleOfTheSheet) {
  const std::vector<Vec2> ring = test::circle(7, 2);
  const FlatMesh mesh = triangulate_ring(ring);
  const FoldableArea whole = whole_part(mesh);
  EXPECT_TRUE(whole.whole);
  EXPECT_EQ(whole.axis, 0);
  EXPECT_EQ(whole.triangles, 5u);
  EXPECT_EQ(whole.area, signed_area(ring));
  for (std::uint32_t i = 0; i < 7; ++i) EXPECT_TRUE(area_holds_ring_vertex(whole, i, 7));
  EXPECT_EQ(area_perimeter(ring, whole), ring);
}

TEST(AreaHoldsRingVertex, HoldsTheStretchRoundTheEndOfTheRing) {
  FoldableArea area;
  area.ring_begin = 6, area.ring_end = 1;
  for (std::uint32_t i : {6u, 7u, 0u, 1u}) EXPECT_TRUE(area_holds_ring_vertex(area, i, 8)) << i;
  for (std::uint32_t i : {2u, 5u}) EXPECT_FALSE(area_holds_ring_vertex(area, i, 8)) << i;
}

TEST(AreaPerimeter, WalksTheStretchOrGivesACreasesPolygon) {
  const std::vector<Vec2> ring = test::circle(8, 1);
  FoldableArea area;
  area.ring_begin = 6, area.ring_end = 1;
  EXPECT_EQ(area_perimeter(ring, area), (std::vector<Vec2>{ring[6], ring[7], ring[0], ring[1]}));
  area.polygon = {{0, 0}, {1, 0}, {0, 1}};
  EXPECT_EQ(area_perimeter(ring, area), area.polygon);
}

TEST(PickArea, ChoosesTheSmallestAreaUnderThePoint) {
  const FoldAnalysis a = analyze(test::trefoil(), 1.0);
  const auto lobe = pick_area(a.mesh, a.areas, {17, 0});  // near the tip of the lobe on +x
  ASSERT_TRUE(lobe.has_value());
  for (const FoldableArea& other : a.areas)
    if (point_in_ring(area_perimeter(a.mesh.vertices, other), {17, 0})) {
      EXPECT_LE(a.areas[*lobe].area, other.area);
    }
  EXPECT_FALSE(pick_area(a.mesh, a.areas, {100, 100}).has_value());
}

TEST(PickArea, PassesOverCreasesPiecesAndAreasOfNoArea) {
  // A unit square cut along its diagonal 0-2, folded about that diagonal.
  FlatMesh mesh;
  mesh.vertices = {{0, 0}, {1, 0}, {1, 1}, {0, 1}};
  mesh.boundary_count = 4;
  mesh.triangles = {{0, 1, 2}, {0, 2, 3}};
  std::vector<FoldableArea> areas = foldable_areas(mesh.vertices, {axis_between(mesh.vertices, 0, 2)});
  const Vec2 p{0.8, 0.2};  // in triangle 0, 1, 2: the side 0 round to 2
  ASSERT_EQ(pick_area(mesh, areas, p), std::optional<std::size_t>{0});
  FoldableArea piece = areas[0];
  piece.area = 0.1, piece.polygon = area_perimeter(mesh.vertices, areas[0]);  // a crease's piece
  areas.push_back(piece);
  FoldableArea nothing = areas[0];
  nothing.area = 0;
  areas.push_back(nothing);
  EXPECT_EQ(pick_area(mesh, areas, p), std::optional<std::size_t>{0});
  FoldableArea smaller = areas[0];
  smaller.area = 0.2;
  areas.push_back(smaller);
  EXPECT_EQ(pick_area(mesh, areas, p), std::optional<std::size_t>{4});
  EXPECT_EQ(pick_area(mesh, areas, {0.2, 0.8}), std::optional<std::size_t>{1});  // the other side
}

// The default axis of Fig. 10 as default_axis draws it: `from` and `to` where the line
// leaves the part's extent either side.
FoldAxis default_line(Vec2 from, Vec2 to) {
  FoldAxis axis;
  axis.kind = FoldAxis::Kind::Default;
  axis.from = from, axis.to = to;
  return axis;
}

TEST(DefaultArea, IsTheSideOfTheLineTowardThePointGiven) {
  // An octagon of radius 1 cut by the line x = 0.2, folded toward +x.
  const FlatMesh mesh = triangulate_ring(test::circle(8, 1));
  const FoldableArea side = default_area(mesh, default_line({0.2, -1}, {0.2, 1}), {1, 0});
  EXPECT_FALSE(side.whole);
  EXPECT_EQ(side.side, -1);  // right of the line upward
  EXPECT_NEAR(signed_area(area_perimeter(mesh.vertices, side)), side.area, 1e-12);
  EXPECT_GT(side.area, 0.2 * signed_area(mesh.vertices));
  EXPECT_LT(side.area, 0.4 * signed_area(mesh.vertices));
  for (Vec2 p : side.polygon) EXPECT_GE(p.x, 0.2 - 1e-12);
  // Vertices 7, 0, 1 lie beyond the line.
  EXPECT_EQ(side.ring_begin, 7u);
  EXPECT_EQ(side.ring_end, 1u);
  std::size_t moved = 0;  // triangles with a corner beyond
  for (const Triangle& t : mesh.triangles)
    moved += std::max({mesh.vertices[t[0]].x, mesh.vertices[t[1]].x, mesh.vertices[t[2]].x}) > 0.2;
  EXPECT_EQ(side.triangles, moved);
  EXPECT_GT(side.triangles, 0u);
  EXPECT_LT(side.triangles, mesh.triangles.size());
}

TEST(DefaultArea, HoldsEveryPieceBeyondALineThatCrossesTheOutlineFourTimes) {
  // The U's arms (x in [-10, -5] and [5, 10], up to y = 10) above the line y = 0: both
  // turn, as a sheet folded along a straight line turns all of it beyond the line.
  const FlatMesh mesh = triangulate_ring(test::u_shape());
  const FoldableArea side = default_area(mesh, default_line({-10, 0}, {10, 0}), {7, 9});
  EXPECT_EQ(side.side, 1);
  EXPECT_NEAR(side.area, 2 * 5 * 10, 1e-9);
  EXPECT_TRUE(point_in_ring(side.polygon, {-7.5, 5}));
  EXPECT_TRUE(point_in_ring(side.polygon, {7.5, 5}));
  EXPECT_FALSE(point_in_ring(side.polygon, {0, 5}));   // the notch between the arms
  EXPECT_FALSE(point_in_ring(side.polygon, {0, -7}));  // the base stays
  // Its ring stretch is the shortest that holds both arms' tops (and so a side of the base).
  for (std::uint32_t i : {2u, 3u, 6u, 7u}) EXPECT_TRUE(area_holds_ring_vertex(side, i, 8)) << i;
  EXPECT_EQ(ring_steps(side.ring_begin, side.ring_end, 8), 5u);
}

TEST(DefaultArea, LeavesRingVerticesOnTheLineOnTheAxis) {
  // A square folded along its diagonal from corner 0 to corner 2, toward corner 1.
  const FlatMesh mesh = triangulate_ring({{0, 0}, {2, 0}, {2, 2}, {0, 2}});
  const FoldableArea side = default_area(mesh, default_line({0, 0}, {2, 2}), {2, 0});
  EXPECT_EQ(side.polygon, (std::vector<Vec2>{{0, 0}, {2, 0}, {2, 2}}));
  EXPECT_NEAR(side.area, 2, 1e-12);
  EXPECT_EQ(side.ring_begin, 1u);
  EXPECT_EQ(side.ring_end, 1u);
  EXPECT_EQ(side.triangles, mesh.triangles.size());  // both hold corner 1, whichever diagonal the mesh took
}

TEST(DefaultArea, IsTheWholePartWhenNothingLiesShortOfTheLine) {
  // A line touching the octagon at its corner 6 (0, -1): all of it is beyond.
  const FlatMesh mesh = triangulate_ring(test::circle(8, 1));
  const FoldableArea all = default_area(mesh, default_line({-1, -1}, {1, -1}), {0, 1});
  EXPECT_TRUE(all.whole);
  EXPECT_EQ(all.side, 0);
  EXPECT_EQ(all.triangles, mesh.triangles.size());
  EXPECT_TRUE(default_area(mesh, default_line({-1, -1}, {1, -1}), {5, -1}).whole);  // no side to pick
}

TEST(PickArea, PicksTheDefaultSideOnlyBeyondItsLine) {
  const FlatMesh mesh = triangulate_ring(test::u_shape());
  const std::vector<FoldableArea> areas{default_area(mesh, default_line({-10, 0}, {10, 0}), {7, 9})};
  EXPECT_EQ(pick_area(mesh, areas, {-7.5, 8}), std::optional<std::size_t>{0});
  EXPECT_EQ(pick_area(mesh, areas, {7.5, 2}), std::optional<std::size_t>{0});
  EXPECT_FALSE(pick_area(mesh, areas, {0, -7}).has_value());  // the side that stays
  EXPECT_FALSE(pick_area(mesh, areas, {0, 5}).has_value());   // outside the part
}

}  // namespace
}  // namespace orchid

// Rules of the chordal axis on the pruned Teddy triangulation.
#include "surface/chordal_axis.h"

#include <gtest/gtest.h>

#include <cmath>
#include <variant>

#include "preprocess/outline.h"
#include "shapes.h"

namespace orchid {
namespace {

std::vector<Vec2> prepared(const std::vector<Vec2>& outline, double spacing) {
  return std::get<PreparedOutline>(prepare_outline(outline, spacing)).ring;
}

TEST(ChordalAxis, IsTheCentroidOfALoneTriangle) {
  const std::vector<Segment> axis = chordal_axis(teddy_triangulation({{0, 0}, {3, 0}, {0, 3}}));
  ASSERT_EQ(axis.size(), 1u);
  EXPECT_EQ(axis[0].a, axis[0].b);
  EXPECT_NEAR(axis[0].a.x, 1, 1e-12);
  EXPECT_NEAR(axis[0].a.y, 1, 1e-12);
}

TEST(ChordalAxis, IsTheMidpointOfTheEdgeBetweenTwoTerminals) {
  const std::vector<Segment> axis = chordal_axis(teddy_triangulation({{0, 0}, {3, 0}, {3, 2}, {0, 2}}));
  ASSERT_EQ(axis.size(), 2u);  // once from each terminal
  for (const Segment& s : axis) {
    EXPECT_EQ(s.a, s.b);
    EXPECT_EQ(s.a, (Vec2{1.5, 1}));
  }
}

TEST(ChordalAxis, RunsAlongTheMiddleOfAStrip) {
  // The strip's corners are pruned; every sleeve joins the midpoints of two rungs.
  const std::vector<Segment> axis = chordal_axis(teddy_triangulation(prepared(test::rectangle(15, 3), 0.3)));
  ASSERT_GT(axis.size(), 40u);
  double lo = INFINITY, hi = -INFINITY;
  for (const Segment& s : axis) {
    EXPECT_NEAR(s.a.y, 1.5, 1e-9);
    EXPECT_NEAR(s.b.y, 1.5, 1e-9);
    lo = std::min({lo, s.a.x, s.b.x}), hi = std::max({hi, s.a.x, s.b.x});
  }
  EXPECT_LT(lo, 3);  // most of the way along
  EXPECT_GT(hi, 12);
}

TEST(ChordalAxis, ReachesFromAJunctionsCentroidToEachOfItsEdges) {
  // A trefoil keeps one junction: three segments from its centroid.
  std::size_t junctions = 0;
  std::vector<Vec2> trefoil;
  for (int i = 0; i < 120; ++i) {
    const double a = 2 * M_PI * i / 120, r = 12 + 8 * std::cos(3 * a);
    trefoil.push_back({r * std::cos(a), r * std::sin(a)});
  }
  const std::vector<Vec2> ring = prepared(trefoil, 1.0);
  const TeddyTriangulation t = teddy_triangulation(ring);
  const std::vector<Segment> axis = chordal_axis(t);
  for (std::size_t i = 0; i < t.classes.size(); ++i) {
    if (t.pruned[i] || t.reclassified[i] != TriangleClass::Junction) continue;
    const Triangle& tri = t.mesh.triangles[i];
    const Vec2 centroid = (ring[tri[0]] + ring[tri[1]] + ring[tri[2]]) * (1.0 / 3);
    std::size_t from_centroid = 0;
    for (const Segment& s : axis) from_centroid += s.a == centroid;
    EXPECT_EQ(from_centroid, 3u);
    ++junctions;
  }
  EXPECT_EQ(junctions, 1u);
}

TEST(ChordalAxis, LeavesOutPrunedTriangles) {
  TeddyTriangulation t = teddy_triangulation({{0, 0}, {3, 0}, {0, 3}});
  t.pruned.assign(1, 1);
  EXPECT_TRUE(chordal_axis(t).empty());
}

}  // namespace
}  // namespace orchid

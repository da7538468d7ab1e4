// Endpoint to centre conversion of elliptical arcs (SVG 1.1 appendix F.6.5, radii
// corrected by F.6.6): centres, angles and sweeps of arcs whose answers are known.
#include "document/svg_arc.h"

#include <gtest/gtest.h>

#include <cmath>

namespace orchid {
namespace {

TEST(SvgArcCentre, QuarterCircleFlagsPickTheCentre) {
  // From (1, 0) to (0, 1) on the unit circle about the origin: small arc turning positive.
  const auto a = svg_arc_centre({{1, 0}, {0, 1}, 1, 1, 0, false, true});
  ASSERT_TRUE(a);
  EXPECT_NEAR(a->centre.x, 0, 1e-12);
  EXPECT_NEAR(a->centre.y, 0, 1e-12);
  EXPECT_NEAR(a->theta1, 0, 1e-12);
  EXPECT_NEAR(a->dtheta, M_PI / 2, 1e-12);
  // The same endpoints, large arc, same sweep: the other centre, three quarters round.
  const auto b = svg_arc_centre({{1, 0}, {0, 1}, 1, 1, 0, true, true});
  ASSERT_TRUE(b);
  EXPECT_NEAR(b->centre.x, 1, 1e-12);
  EXPECT_NEAR(b->centre.y, 1, 1e-12);
  EXPECT_NEAR(b->dtheta, 3 * M_PI / 2, 1e-12);
  // Sweep 0 turns the negative way.
  const auto c = svg_arc_centre({{1, 0}, {0, 1}, 1, 1, 0, false, false});
  ASSERT_TRUE(c);
  EXPECT_NEAR(c->centre.x, 1, 1e-12);
  EXPECT_NEAR(c->dtheta, -M_PI / 2, 1e-12);
}

TEST(SvgArcCentre, RadiiTooSmallAreScaledToReach) {
  // F.6.6: Lambda = 25 + 0 -> radii times 5: rx 5, ry 10, centred on the chord. Radii of
  // 1e-160 too, though x1'/rx = 5e160 squares past the doubles.
  for (const double r : {1.0, 1e-160}) {
    const auto a = svg_arc_centre({{0, 0}, {10, 0}, r, 2 * r, 0, false, true});
    ASSERT_TRUE(a) << r;
    EXPECT_NEAR(a->rx, 5, 1e-12);
    EXPECT_NEAR(a->ry, 10, 1e-12);
    EXPECT_NEAR(a->centre.x, 5, 1e-12);
    EXPECT_NEAR(a->centre.y, 0, 1e-12);
    EXPECT_NEAR(std::fabs(a->dtheta), M_PI, 1e-12);
    EXPECT_NEAR(a->at(a->theta1 + a->dtheta).x, 10, 1e-12);
  }
}

TEST(SvgArcCentre, TheEllipsesTurnIsInDegreesAndEndsMeet) {
  // rx 2 along the y axis (turned 90 degrees), from the top of the ellipse to its side.
  const auto a = svg_arc_centre({{0, 2}, {-1, 0}, 2, 1, 90, false, true});
  ASSERT_TRUE(a);
  EXPECT_NEAR(a->centre.x, 0, 1e-12);
  EXPECT_NEAR(a->centre.y, 0, 1e-12);
  EXPECT_EQ(a->cos_phi, 0);
  EXPECT_EQ(a->sin_phi, 1);
  const Vec2 start = a->at(a->theta1), end = a->at(a->theta1 + a->dtheta);
  EXPECT_NEAR(start.x, 0, 1e-12);
  EXPECT_NEAR(start.y, 2, 1e-12);
  EXPECT_NEAR(end.x, -1, 1e-12);
  EXPECT_NEAR(end.y, 0, 1e-12);
}

TEST(SvgArcCentre, RadiiUnderTheSmallestNormalDoubleKeepTheirProportion) {
  const auto b = svg_arc_centre({{0, 0}, {0, 10}, 1e-310, 2e-310, 0, false, true});
  ASSERT_TRUE(b);
  EXPECT_NEAR(b->rx, 2.5, 1e-9);
  EXPECT_NEAR(b->ry, 5, 1e-9);
}

TEST(SvgArcCentre, RadiiThatDwarfTheChordPutTheLargeArcsCentreFarOff) {
  // The large arc of a circle of radius 1e160 through (0,0) and (10,0): its centre is
  // 1e160 off the chord, not a straight line (ratios 1e-160 vanish squared).
  const auto a = svg_arc_centre({{0, 0}, {10, 0}, 1e160, 1e160, 0, true, true});
  ASSERT_TRUE(a);
  EXPECT_NEAR(a->centre.x, 5, 1e-6);
  EXPECT_NEAR(std::fabs(a->centre.y) / 1e160, 1, 1e-12);
  EXPECT_NEAR(std::fabs(a->dtheta), 2 * M_PI, 1e-12);
  const Vec2 end = a->at(a->theta1 + a->dtheta);
  EXPECT_NEAR(end.x / 1e160, 0, 1e-12);  // relative: its ends are 10 apart on a circle 1e160 across
}

TEST(SvgArcCentre, DegenerateArcsHaveNoCentre) {
  EXPECT_FALSE(svg_arc_centre({{1, 1}, {1, 1}, 5, 5, 0, false, true}));  // F.6.2: omitted
  EXPECT_FALSE(svg_arc_centre({{0, 0}, {1, 1}, 0, 5, 0, false, true}));  // F.6.2: a line
  EXPECT_FALSE(svg_arc_centre({{0, 0}, {1e-300, 0}, 1e300, 1e300, 0, false, true}));  // no centre a double holds
}

}  // namespace
}  // namespace orchid

// Elliptical arcs as SVG path data writes them (endpoint parameterization) converted to
// their centre parameterization, by SVG 1.1 appendix F.6.
#pragma once

#include <optional>

#include "geometry/vec.h"

namespace orchid {

// An arc's endpoint parameters (SVG 1.1 appendix F.6.1): from the current point `from`
// to `to`, radii rx and ry, the ellipse's x axis turned `x_axis_degrees`, and the flags.
struct SvgArcEndpoints {
  Vec2 from, to;
  double rx = 0, ry = 0, x_axis_degrees = 0;
  bool large_arc = false, sweep = false;
};

// The same arc about its centre (F.6.5): the point at angle t is
// centre + R(phi) (rx cos t, ry sin t), for t from theta1 to theta1 + dtheta.
struct SvgArcCentre {
  Vec2 centre;
  double rx = 0, ry = 0, sin_phi = 0, cos_phi = 1;
  double theta1 = 0, dtheta = 0;

  Vec2 at(double t) const;
};

// The arc about its centre, with radii too small to reach scaled up (F.6.6). nullopt
// when the arc is a straight line (a radius is 0, F.6.2) or nothing (from == to, F.6.2),
// or when the radii so dwarf the chord that no centre can be computed (a line then too).
std::optional<SvgArcCentre> svg_arc_centre(const SvgArcEndpoints& arc);

}  // namespace orchid

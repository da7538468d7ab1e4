// The labellum from one profile stroke (orchid paper section 3.4, Fig. 3): open
// ellipse-like isolines between points of equal parameter on the two halves of the
// profile, a bicubic B-spline through them, and a rippled lip.
#pragma once

#include <vector>

#include "geometry/mesh.h"
#include "geometry/vec.h"

namespace orchid {

// Readings of the paper, made here:
// - The profile is split at its lowest point; each half is parameterised by arc length
//   from there (s = 0) to its end (s = 1), and the points at equal s bound one isoline.
// - An isoline is a horizontal ellipse through those two points (its major axis between
//   them) bulging toward the viewer, open at the back: it runs on past both points for
//   kOpening of angle behind them, leaving the opening the fold of the labellum makes.
// - "The minor axis of this contour is proportional to the ratio of the contour's
//   height and the total height of the labellum. The maximum diameter is equal to the
//   labellum height": the minor axis is H * (h / H) = h, h the isoline's height above the
//   lowest point and H the profile's height.
// - The lip is the rim (s = 1), where the rows are densest ("more sample points are used
//   in this region"), and the ripple rho(s, t) = s * hmax * sin(n 2 pi t) sin(0.5 2 pi t)
//   grows toward it, t running along the isolines; it displaces the tessellated vertices
//   along their normals.
Mesh3 build_labellum(const std::vector<Vec2>& profile, double ripple_height, int ripple_count,
                     std::size_t resolution = 30);

}  // namespace orchid

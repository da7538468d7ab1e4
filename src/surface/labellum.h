// The labellum from one profile stroke (orchid paper section 3.4, Fig. 3): open
// ellipse-like isolines between points of equal parameter on the two halves of the
// profile, a bicubic B-spline through them, and a rippled lip.
#pragma once

#include <cstddef>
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
// Beyond the paper:
// - `depth` scales the minor axis and the opening behind the profile (DESIGN.md section
//   3): 1 is the paper's pouch, 0 a flat lip filling the profile in the canvas plane (the
//   isolines straight, nothing behind), in between a shallow cup.
// - The paper's 30 x 30 grid shows "a sine wave with 10 periods before the ripples start
//   to look like zig zags"; here the grid follows the ripple (labellum_grid).
// - The lowest point, where every isoline shrinks to nothing, is one vertex (the pole),
//   fanned to the first row.

// The tessellation for a ripple of `ripple_count` waves: `columns` steps along the
// isolines (t), at least 30 and a multiple of 8 per wave, so that every wave has 8
// samples and its crests are sampled; `rows` steps from the pole to the rim (s), at
// least 30 and 2 per wave, spaced three times as close at the rim as at the pole.
struct LabellumGrid {
  std::size_t columns = 30, rows = 30;
};
LabellumGrid labellum_grid(int ripple_count);
// What build_labellum makes of that grid: 1 + rows * (columns + 1) vertices and
// columns * (2 rows - 1) triangles (the pole's fan, then two a cell).
std::size_t labellum_triangles(int ripple_count);

// The labellum of `profile` (at least two points, not all at one height), in canvas
// coordinates, the front toward +z; uvs are (t, s).
Mesh3 build_labellum(const std::vector<Vec2>& profile, double ripple_height, int ripple_count, double depth = 1);

}  // namespace orchid

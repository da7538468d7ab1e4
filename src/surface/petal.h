// Petals and sepals from three strokes (orchid paper section 3.3, Fig. 2): a central
// axis and the left and right edges, each drawn from the base to the tip, warped by
// modifier strokes.
#pragma once

#include <vector>

#include "document/modifier.h"
#include "geometry/mesh.h"
#include "surface/bspline.h"

namespace orchid {

struct PetalSurface {
  BSplineSurface surface;       // clamped: it reaches the net's boundary
  FlatMesh layout;              // the unwarped surface as a flat cutout: the ring first, counter-clockwise
  std::vector<Vec2> outline;    // that ring
  Mesh3 mesh;                   // the warped surface, vertex for vertex and triangle for triangle the layout
};

// The control net has `rows` rows from base to tip and `columns` (odd) across: the
// middle column on the axis, the others spaced evenly toward the left and right strokes
// at the same fraction of their length. Edge strokes that stop short of the axis's
// ends are extended straight to them ("extrapolated and clipped on the central axis").
// An `across` modifier displaces the row at its fraction along the axis by its curve
// (x from -1, the left edge, to 1, the right), fading linearly to zero toward both ends
// of the axis; an `along` modifier displaces every row by its curve at that row's
// fraction.
PetalSurface build_petal(const std::vector<Vec2>& axis, const std::vector<Vec2>& left, const std::vector<Vec2>& right,
                         const std::vector<Modifier>& modifiers, std::size_t rows = 12, std::size_t columns = 7,
                         std::size_t resolution = 30);

}  // namespace orchid

// Petals and sepals from three strokes (orchid paper section 3.3, Fig. 2): a central
// axis and the left and right edges, each drawn from the base to the tip, warped by
// modifier strokes.
#pragma once

#include <vector>

#include "document/modifier.h"
#include "geometry/mesh.h"
#include "surface/bspline.h"
#include "surface/petal_rows.h"

namespace orchid {

struct PetalSurface {
  BSplineSurface surface;       // natural ends: it reaches the net's boundary
  FlatMesh layout;              // the unwarped surface as a flat cutout: the ring first, counter-clockwise
  std::vector<Vec2> outline;    // that ring
  Mesh3 mesh;                   // the warped surface, vertex for vertex and triangle for triangle the layout
  PetalRows rows;               // the strokes' fitted curves, the mesh's rows along and how closely they follow
};

// The control net has a row for each knot of the strokes' fitted curves (surface/
// petal_rows.h), from base to tip, and `columns` (odd, at least 5) across: its
// boundary columns are the edges' control points and the surface's middle iso-curve
// (u = 1/2) is the axis's curve, so that the petal is the shape drawn (orchid paper
// section 3.3). Between them the columns run evenly toward the edges. The mesh is
// `resolution` steps across and the fit's mesh rows along; where it would turn over
// (an edge running across its rows, as a shallow zigzag's teeth do), the strokes are
// fitted again with fewer spans (surface/petal.cpp).
// An `across` modifier displaces the row at its fraction along the axis by its curve
// (x from -1, the left edge, to 1, the right), fading linearly to zero toward both ends
// of the axis; an `along` modifier displaces every row by its curve at that row's
// fraction.
PetalSurface build_petal(const std::vector<Vec2>& axis, const std::vector<Vec2>& left, const std::vector<Vec2>& right,
                         const std::vector<Modifier>& modifiers, std::size_t columns = 7, std::size_t resolution = 30);

// The triangles build_petal makes of these strokes with these columns and resolution,
// exactly (its base and tip rows collapse to a point, leaving one triangle a step):
// 2 resolution (mesh rows - 1), at most 2 resolution (budget::kPetalMeshRows - 1).
std::size_t petal_triangles(const std::vector<Vec2>& axis, const std::vector<Vec2>& left,
                            const std::vector<Vec2>& right, std::size_t columns = 7, std::size_t resolution = 30);

}  // namespace orchid

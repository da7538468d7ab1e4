// Folding about a curved crease (sculpture paper sections 5 and 9: "creasing doesn't have
// to be restricted to a straight line"). The crease's hinge is a polyline; each vertex of
// the lifted piece turns, rigidly, about a straight hinge line of its own: the crease's
// segment lines near it, blended by a smooth weight that is all the nearest segment's as
// the vertex nears the crease. So the sheet stays continuous (no tear where neighbouring
// vertices see different segments), the crease itself stays put, and next to the crease
// the sheet turns exactly as paper turns about the crease's tangent there.
//
// Why some stretch remains: a crease that stays in the plane of the unlifted side keeps
// its curvature k there, but the lifted sheet, leaving at the fold angle a, meets it with
// a geodesic curvature of only k cos a, so no surface through the fixed crease is isometric
// to the flat piece. Turning about the crease's tangent keeps every length across the
// crease and leaves a stretch along it of about r k (1 - cos a) at distance r, the least
// any sheet through the fixed crease can have to first order; the analysis reports it.
#pragma once

#include <vector>

#include "geometry/mesh.h"
#include "geometry/vec.h"

namespace orchid {

// The straight hinge line a flat point turns about: through the point's foot
// p - distance * normal, along normal's perpendicular.
struct HingeFrame {
  Vec2 normal;          // unit, in the plane, toward the lifted side
  double distance = 0;  // of the point from its hinge line, along normal
  // Where on the crease the point hangs from: the segments' nearest points, blended by
  // the same weights (on the crease for points near it, near it for the rest).
  Vec2 foot;
};

// The hinge frame of flat point `p` for the polyline `hinge` (2 or more distinct points,
// the lifted piece on its left). Each segment's line weighs by the integral along the
// segment of 1 / d^4 (d: distance from p), in closed form; a point on the hinge (within
// 1e-12 of its length) gets its segment's line and distance 0. For 2 points, or
// collinear ones, the frame is the straight line's.
HingeFrame hinge_frame(const std::vector<Vec2>& hinge, Vec2 p);

// Where `p` hangs from on the crease (HingeFrame::foot): a later fold carries it from
// there, as a straight fold's vertices hang from their foot on its axis.
Vec2 hinge_foot(const std::vector<Vec2>& hinge, Vec2 p);

// Turns each vertex marked `moving` by `angle` radians (positive toward +z) about the
// hinge line of `flat[i]`, its place on the flat sheet lying at height plane_z, wherever
// earlier folds have moved it: the turn is the sheet's there, so a child folded before
// is carried by the same smooth field as the sheet around its hinge. (Turning it about
// the line of its hang point on the child's axis instead would lever the small changes
// of that line along the axis out to the child's far edge and squeeze it.) Rigidity 1
// (a crease is a hinge). All arrays are parallel.
void apply_curved_crease(const std::vector<Vec2>& hinge, double angle, double plane_z, const std::vector<Vec2>& flat,
                         const std::vector<char>& moving, std::vector<Vec3>& positions);

// The worst |3D edge / flat edge - 1| over `flat`'s edges when the crease alone folds
// the vertices `moving` from `unfolded` (the analysis's figure; both laws are the hinge).
double curved_crease_stretch(const std::vector<Vec2>& hinge, double angle, double plane_z, const FlatMesh& flat,
                             const std::vector<char>& moving, const std::vector<Vec3>& unfolded);

}  // namespace orchid

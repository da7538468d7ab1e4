// Folding a foldable area about its axis (sculpture paper sections 6.4, 6.5 and 9).
#pragma once

#include <optional>
#include <vector>

#include "document/fold_law.h"
#include "geometry/vec.h"

namespace orchid {

struct FoldSpec {
  Vec2 origin;                 // a point of the axis line (flat, canvas coordinates)
  Vec2 direction;              // unit, along the axis
  Vec2 normal;                 // unit, in the plane, toward the side that moves
  double plane_z = 0;          // the height of the flat sheet
  double angle = 0;            // radians; positive lifts toward the viewer (+z)
  double arc = 0.5, rigidity = 0;
  FoldLaw law = FoldLaw::Linear;
};

// The share of the fold angle a vertex at t = d / dmax turns by: Eq. 1 gives t. Section
// 6.5's options reshape it: (1 - rigidity) t^p + rigidity with p = 4^(0.5 - arc), so the
// defaults (arc 0.5, rigidity 0) are Eq. 1 exactly, rigidity 1 is cardboard (every vertex
// the whole angle), a low arc folds late and flat, a high arc early and round.
double fold_profile(double t, double arc, double rigidity);

// Folds the vertices marked `moving`: each hangs from a flat point (`anchor`: its flat
// position, or for a vertex of a child area folded before, the foot of that on the
// child's axis); at signed distance r of the anchor from the axis (along `normal`) the
// sheet turns by angle * fold_profile(|r| / dmax), dmax being the largest |r| of the
// moving vertices' flat positions (`extent`, or the anchors when null). The linear law
// rotates rigidly about the axis (Eq. 1, which stretches the sheet, as section 9 says);
// the isometric law lays the sheet on the curve whose tangent turns by that angle, so
// lengths across the axis are kept. The vertex's offset from its anchor (what earlier
// folds did) turns with the sheet there. All arrays are parallel.
void apply_fold(const FoldSpec& fold, const std::vector<Vec2>& anchor, const std::vector<char>& moving,
                std::vector<Vec3>& positions, const std::vector<Vec2>* extent = nullptr);

// The angle (radians) that makes the point `at` look dragged by `drag` in the front view
// (section 7.2: a drag orthogonal to the axis): under the fold's law, arc and rigidity,
// its distance from the axis as seen from the front becomes d_at + drag . normal.
// Solved by bisection over the angles for which that distance still shrinks. nullopt
// when the drag is away from the axis, which a fold cannot show (or `at` is not on the
// side that moves, or nothing moves).
std::optional<double> angle_from_drag(const FoldSpec& fold, Vec2 at, Vec2 drag, double dmax);

}  // namespace orchid

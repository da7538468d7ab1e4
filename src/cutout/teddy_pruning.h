// Teddy's triangle classes and its pruning of small branches (Igarashi et al. 1999;
// sculpture paper section 5, Fig. 8, and section 6.2, Fig. 9), on the boundary-only
// constrained Delaunay triangulation of an outline. The fold analysis finds its axes on
// the pruned triangulation, and the column inflates about its chordal axis: the two
// share this one value.
#pragma once

#include <cstdint>
#include <vector>

#include "cutout/triangle_dual.h"
#include "geometry/mesh.h"

namespace orchid {

// Teddy's classes (Igarashi et al. 1999; the sculpture paper's Fig. 8): a terminal
// triangle has two edges on the silhouette, a sleeve one, a junction none. (The
// paper's text says "one, two or no" in that order; its Fig. 8 and Teddy agree on
// two, one, none, which is what is meant.)
enum class TriangleClass : std::uint8_t { Terminal, Sleeve, Junction };

// How far outside the semicircle a branch vertex may stand and still be pruned. A
// right-angled corner's vertex lies exactly on the circle over its diagonal (Thales),
// and resampled near-cocircular corners a hair either side of it: without this slack
// every corner of a rectangle would become a foldable area. (Section 6.3's fall-back
// judges the edges it might fold about by the same circle.)
inline constexpr double kSemicircleSlack = 0.15;

// The class of a triangle with this many silhouette edges (three, a lone triangle, is a
// terminal too).
TriangleClass class_of(int silhouette_edges);

struct TeddyTriangulation {
  FlatMesh mesh;                            // the boundary-only triangulation of the ring
  std::vector<TriangleClass> classes;       // of every triangle, before pruning
  std::vector<char> pruned;                 // per triangle: cut away as too small to fold
  std::vector<TriangleClass> reclassified;  // of every kept triangle, after pruning
};

// Classes and pruning of `mesh`, a boundary-only triangulation whose vertices are its
// ring (counter-clockwise, as cgal/triangulate.h makes it), given its dual.
//
// Pruning (section 6.2, Fig. 9): from each terminal, a walk through sleeves towards
// the first junction; at every edge it crosses, the stretch of the ring cut off so far
// must lie within the semicircle on that edge (kSemicircleSlack beyond it at most).
// A branch that reaches its junction so is too small to fold, and is pruned. Beyond
// the paper's single pass, the kept triangles are then reclassified and pruned again
// (at most 32 rounds), as Teddy merges branches, until nothing more fits: a resampled
// round lobe needs a few. A pruned triangle keeps in `reclassified` the class it had
// when it was cut away.
TeddyTriangulation teddy_triangulation(FlatMesh mesh, const TriangleDual& dual);

// The same of a prepared outline `ring` (counter-clockwise, simple): its boundary-only
// triangulation (cgal/triangulate.h) and that one's dual made here. What the column
// inflates about, without the rest of the fold analysis.
TeddyTriangulation teddy_triangulation(const std::vector<Vec2>& ring);

}  // namespace orchid

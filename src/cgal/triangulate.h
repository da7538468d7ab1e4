// Constrained Delaunay triangulation of an outline (sculpture paper, section 6.1), by
// CGAL. Implemented in cgal/cgal.cpp, the one translation unit that includes CGAL; its
// types never leave it.
#pragma once

#include <vector>

#include "geometry/mesh.h"
#include "geometry/vec.h"

namespace orchid {

// Triangulates the region inside `ring` (a simple, counter-clockwise ring of at least
// three points) with every ring edge kept as a constraint, and with the `interior`
// points (each strictly inside, none on the ring) as extra vertices. The result's
// vertices are the ring's, then the interior ones, in the given order; triangles are
// counter-clockwise, each rotated to start at its smallest index and sorted, so the
// output does not depend on CGAL's internal order.
//
// Constraints go in the way DESIGN.md asks (points spatially sorted and inserted
// first, then the constraints between their handles, as insert_constraints does).
FlatMesh triangulate_ring(const std::vector<Vec2>& ring, const std::vector<Vec2>& interior = {});

// The same boundary-only triangulation with the ring inserted as one closed polyline
// constraint (insert_constraint(range, true)), which locates every point in turn: the
// slow way, kept only so the benchmarks can show what the fast way saves.
FlatMesh triangulate_ring_as_polyline_constraint(const std::vector<Vec2>& ring);

}  // namespace orchid

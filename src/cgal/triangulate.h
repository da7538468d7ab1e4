// Constrained Delaunay triangulation of an outline (sculpture paper, section 6.1), by
// CGAL. Implemented in cgal/cgal.cpp, the one translation unit that includes CGAL; its
// types never leave it.
#pragma once

#include <array>
#include <cstddef>
#include <cstdint>
#include <optional>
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

// A sheet whose hinges are to be edges (sculpture paper sections 6.4 and 9: a fold turns
// about its axis as paper about a crease): its points, the ring's first, the outline as a
// loop of point indices (the ring's in order, with points on its edges spliced in), and
// the hinges' segments as pairs of point indices.
struct HingedSheet {
  std::vector<Vec2> points;
  std::size_t ring_size = 0;
  std::vector<std::uint32_t> outline;
  std::vector<std::array<std::uint32_t, 2>> hinges;
};

// Triangulates the region inside the outline loop with every outline and hinge segment an
// edge; only the outline bounds the region (a hinge has the sheet on both sides). The
// result's vertices are `points` in order, boundary_count the ring's size; triangles as
// triangulate_ring orders them. nullopt when the segments cross or pass through a point
// other than their ends, or a point is listed twice: the caller's segments were wrong.
std::optional<FlatMesh> triangulate_with_hinges(const HingedSheet& sheet);

// The same boundary-only triangulation with the ring inserted as one closed polyline
// constraint (insert_constraint(range, true)), which locates every point in turn: the
// slow way, kept only so the benchmarks can show what the fast way saves.
FlatMesh triangulate_ring_as_polyline_constraint(const std::vector<Vec2>& ring);

}  // namespace orchid

// The level-of-detail points of a cutout, sculpture paper section 6.6: "a vertex mesh
// on top of the surface silhouette whereby each point in the mesh is equal distant
// apart", the points outside dropped.
#pragma once

#include <cstddef>
#include <vector>

#include "geometry/segment_grid.h"
#include "geometry/vec.h"

namespace orchid {

// Points of the triangular lattice of side `spacing` (rows `spacing * sqrt(3) / 2`
// apart, odd rows shifted by half a side, anchored at the canvas origin so the lattice
// does not move with the outline) that lie inside `ring` and at least `clearance`
// from it. A triangular lattice keeps every neighbour equally far, and unlike a square
// grid has no four cocircular points, so its Delaunay triangulation is unique.
// Rows are found by a scanline over the ring's edges, and the clearance by a bucket
// grid of the edges (geometry/segment_grid.h): O(n + points) for a ring whose edges are
// about `spacing` long. Points are kept `clearance` from the segments `keep_clear` too (a
// part's hinges, cutout/hinge_cut.h), as from the ring.
std::vector<Vec2> interior_lattice(const std::vector<Vec2>& ring, double spacing, double clearance,
                                   const std::vector<Segment>& keep_clear = {});

// How many points interior_lattice would return, roughly (area over a lattice cell),
// so that absurd requests can be refused before any work.
double estimate_lattice_points(double area, double spacing);

}  // namespace orchid

// The paper cutout surface: a prepared outline and its interior lattice, triangulated
// together (sculpture paper sections 6.1 and 6.6).
#pragma once

#include <vector>

#include "geometry/mesh.h"
#include "geometry/vec.h"

namespace orchid {

// `ring` is a prepared outline (preprocess/outline.h) whose edges are about `spacing`
// long; interior points are `spacing` apart and kept half a spacing off the ring, which
// keeps the triangles next to the ring well shaped.
FlatMesh build_cutout_surface(const std::vector<Vec2>& ring, double spacing);

}  // namespace orchid

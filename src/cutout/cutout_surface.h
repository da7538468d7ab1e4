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
//
// `hinges` are the lines the part's folds and creases turn about (polylines, ending
// anywhere: cutout/hinge_cut.h clips them): their stretches inside the part become rows
// of mesh edges about `spacing` long, the lattice kept half a spacing off them as off
// the ring, so a fold about one moves whole triangles. Where hinges meet the outline
// between ring vertices, their points come after the ring's (boundary_count stays the
// ring's size, whose numbering the fold analysis shares), before the lattice's. With no
// hinges the mesh is the same as without the argument.
FlatMesh build_cutout_surface(const std::vector<Vec2>& ring, double spacing,
                              const std::vector<std::vector<Vec2>>& hinges = {});

}  // namespace orchid

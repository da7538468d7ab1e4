// The level-of-detail mesh a column inflates best (DESIGN.md section 3): the outline,
// a collar of points just inside it and the interior lattice, triangulated together.
#pragma once

#include <vector>

#include "geometry/mesh.h"
#include "geometry/vec.h"

namespace orchid {

// `ring` is a prepared outline (counter-clockwise, its edges about `spacing` long). The
// collar runs 0.4 spacings inside the ring, a point on the bisector of each corner
// (those too near the ring or the last one dropped), so that the body's steep flanks get
// two rows of triangles, not one; the lattice (cutout/lattice.h) keeps 0.9 spacings off
// the ring. The result's first vertices are the ring's, then the collar's, then the
// lattice's (cgal/triangulate.h).
FlatMesh column_layout(const std::vector<Vec2>& ring, double spacing);

}  // namespace orchid

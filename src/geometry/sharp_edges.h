// Sharp edges of a folded sheet: where paper is creased it shows a crisp line, not a
// shading band, so vertices on an edge where the surface turns sharply are split, each
// side shaded from its own faces (the auto-smooth of modelling tools).
#pragma once

#include "geometry/mesh.h"

namespace orchid {

// Splits every vertex of `mesh` whose triangles fall into several fans joined only
// across edges where the face normals turn by more than `degrees`: the fan of the
// vertex's first triangle keeps it, each other fan gets a copy appended (position,
// normal and uv copied), its triangles renumbered to it. Then recomputes the normals
// (geometry/mesh_normals.h). A mesh with no such edge is left as it is, normals aside.
// O(triangles).
void split_sharp_edges(Mesh3& mesh, double degrees);

}  // namespace orchid

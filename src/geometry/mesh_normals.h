// Vertex normals of a deformed surface.
#pragma once

#include "geometry/mesh.h"

namespace orchid {

// Area-weighted face normals, summed at each vertex and normalised (triangles are
// counter-clockwise seen from the side the normals face). A vertex in no triangle, or
// whose faces cancel, keeps the normal it had.
void recompute_normals(Mesh3& mesh);

}  // namespace orchid

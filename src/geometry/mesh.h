// Triangle meshes handed between stages: a flat one (the paper cutout in canvas
// coordinates) and a 3D one (the posed part).
#pragma once

#include <array>
#include <cstdint>
#include <vector>

#include "geometry/vec.h"

namespace orchid {

using Triangle = std::array<std::uint32_t, 3>;

// A triangulated region of the plane. Triangles are counter-clockwise. The first
// `boundary_count` vertices are the outline, in ring order; the rest are off the ring's
// numbering: interior, or where a hinge meets a ring edge (cutout/cutout_surface.h).
struct FlatMesh {
  std::vector<Vec2> vertices;
  std::vector<Triangle> triangles;
  std::size_t boundary_count = 0;
};

// A surface in space, with per-vertex unit normals and texture coordinates.
struct Mesh3 {
  std::vector<Vec3> positions;
  std::vector<Vec3> normals;
  std::vector<Vec2> uvs;
  std::vector<Triangle> triangles;
};

}  // namespace orchid

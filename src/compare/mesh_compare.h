// Comparing two sets of meshes with the order of vertices and triangles ignored: what
// `orchidc compare a.glb b.glb` reports, and what golden tests of meshes can use.
#pragma once

#include <string>
#include <vector>

#include "export/gltf_reader.h"

namespace orchid {

struct MeshDifference {
  std::string mesh;                   // its name
  std::string what;                   // one line: what differs, and by how much
};

struct MeshComparison {
  std::size_t meshes = 0, vertices = 0, triangles = 0;  // of A
  double max_deviation = 0;  // largest distance from a vertex of A to its match in B
  std::vector<MeshDifference> differences;
  bool equal() const { return differences.empty(); }
};

// Meshes are matched by name. Within a pair, every vertex of A must have its own
// vertex of B within `tolerance` (a one-to-one matching, found through a hash grid of
// cell `tolerance`: O(n)), and the triangles, mapped through that matching, must be
// the same set (each triangle's winding kept, its starting corner ignored).
MeshComparison compare_meshes(const std::vector<NamedMesh>& a, const std::vector<NamedMesh>& b, double tolerance);

}  // namespace orchid

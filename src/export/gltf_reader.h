// Reading glTF back (any glTF 2.0 file, not only orchidc's), for `orchidc compare`.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "base/problems.h"
#include "geometry/mesh.h"

namespace orchid {

// One node's mesh, every triangle primitive merged, in world coordinates (node
// transforms applied).
struct NamedMesh {
  std::string name;  // the node's name, else the mesh's, else "node N"
  std::vector<Vec3> positions;
  std::vector<Triangle> triangles;
};

// The meshes of the default scene (or of every scene's nodes, if there is no default),
// in node order. Problems: CannotOpen, or BadInput with tinygltf's message.
std::optional<std::vector<NamedMesh>> read_gltf_meshes(const std::string& path, Problems& problems);

// The same from bytes in memory (binary glTF when they start with "glTF"); `name` is
// used in messages, and external buffers are read from `folder` (the file's own folder
// for read_gltf_meshes; pass "" to refuse them).
std::optional<std::vector<NamedMesh>> read_gltf_meshes_from_memory(const std::string& bytes, const std::string& name,
                                                                   const std::string& folder, Problems& problems);

}  // namespace orchid

// Reading glTF back (any glTF 2.0 file, not only orchidc's), for `orchidc compare`.
// Its inputs come from anywhere (users' CI), so every file goes through the one door
// (base/input_file.h) and every count is checked against a stated limit before it is
// read (DESIGN.md section 5).
#pragma once

#include <cstddef>
#include <optional>
#include <string>
#include <vector>

#include "base/input_file.h"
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

// What one glTF may hold. Past a limit the glTF is refused, naming the number and the
// limit; each is over a hundred times the largest sample's glTF (7291 vertices, 14046
// triangles). The worst case admitted takes about 20 s and 0.5 GB (README, compare).
struct GltfLimits {
  std::size_t max_bytes = std::size_t{64} << 20;   // the file and every file it names, together
  std::size_t max_nodes = std::size_t{1} << 16;    // nodes in the file, and node visits in all scenes
  std::size_t max_primitives = std::size_t{1} << 16;  // triangle primitives read (each instance counts)
  std::size_t max_vertices = std::size_t{1} << 20;    // positions read, in all (1M)
  std::size_t max_indices = std::size_t{3} << 21;     // indices read, in all (2M triangles)
};

// The meshes of the default scene (or of every scene's nodes, if there is no default),
// in node order. Buffer and image uris resolve inside the file's folder or one of
// `assets`. Problems: CannotOpen; BadInput with tinygltf's message, a refused uri, a
// count past a limit, or "malformed glTF: ..." (nodes that are not strict trees,
// accessors that do not fit their buffers).
std::optional<std::vector<NamedMesh>> read_gltf_meshes(const std::string& path, Problems& problems,
                                                       const std::vector<std::string>& assets = {},
                                                       const GltfLimits& limits = {});

// The same from bytes in memory (binary glTF when they start with "glTF"); `name` is
// used in messages, and external files are read from `folders` (folders_of(path) for
// read_gltf_meshes; an empty InputFolders refuses them).
std::optional<std::vector<NamedMesh>> read_gltf_meshes_from_memory(const std::string& bytes, const std::string& name,
                                                                   const InputFolders& folders, Problems& problems,
                                                                   const GltfLimits& limits = {});

}  // namespace orchid

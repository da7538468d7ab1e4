// glTF 2.0 output (DESIGN.md section 4); with the glTF reader, the only code that
// touches tinygltf.
#pragma once

#include <optional>
#include <string>

#include "base/problems.h"
#include "flower/flower.h"

namespace orchid {

enum class GltfContainer {
  Text,    // .gltf, the buffer embedded as a data URI
  Binary,  // .glb
};

// One scene; a root node named after the flower; a child node and a mesh per part
// (named by its id) with POSITION, unit NORMAL, TEXCOORD_0 and indices; a double-sided
// PBR material per part; extras.orchid on each node (kind, layer, fold axes). In
// metres, +Y up, the front facing +Z. The same flower always gives the same bytes.
// nullopt, with a ToolFailed problem (a bug in orchidc), if tinygltf cannot serialise it.
std::optional<std::string> write_gltf(const Flower& flower, GltfContainer container, Problems& problems);

}  // namespace orchid

// A glTF's JSON measured before tinygltf parses it: tinygltf builds a whole DOM (then
// its own copy) and walks nested values recursively, so a JSON of millions of tiny
// values, or of arrays nested a million deep, would cost gigabytes or the stack.
#pragma once

#include <cstddef>
#include <string>

namespace orchid {

struct GltfJsonLimits {
  std::size_t max_values = std::size_t{1} << 21;  // JSON values of every kind (objects, arrays, numbers, ...)
  std::size_t max_depth = 64;                     // arrays and objects inside one another
  std::size_t max_nodes = std::size_t{1} << 16;   // elements of the top-level "nodes" array
  std::size_t max_vertices = std::size_t{1} << 20;  // the count of any one VEC3 accessor
  std::size_t max_indices = std::size_t{3} << 21;   // the count of any one SCALAR accessor
};

// Why `json` (the glTF's JSON, or a GLB's JSON chunk) is refused, or "" when it is within
// the limits or is not JSON at all (tinygltf says what is wrong with it then).
std::string gltf_json_refusal(const char* json, std::size_t size, const GltfJsonLimits& limits = {});

}  // namespace orchid

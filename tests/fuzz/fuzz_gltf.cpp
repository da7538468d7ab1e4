// Fuzz target for the glTF reader behind `orchidc compare` (tinygltf plus orchidc's
// accessor and node walking) and for the PNG chunk filter: any bytes give meshes or a
// problem, never a crash or a sanitizer report.
#include <cstddef>
#include <cstdint>
#include <string>

#include "compare/mesh_compare.h"
#include "export/gltf_reader.h"
#include "render/png_chunks.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace orchid;
  const std::string bytes(reinterpret_cast<const char*>(data), size);
  Problems problems;
  if (auto meshes = read_gltf_meshes_from_memory(bytes, "fuzz.glb", {}, problems)) {
    std::size_t vertices = 0;
    for (const NamedMesh& m : *meshes) vertices += m.positions.size();
    if (vertices < 20000) (void)compare_meshes(*meshes, *meshes, 1e-6);
  }
  (void)strip_png_metadata(bytes);
  return 0;
}

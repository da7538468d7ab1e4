// Fuzz target for the glTF reader behind `orchidc compare` (tinygltf, orchidc's JSON
// measure, node walking and accessors, and the files a glTF names): any bytes give
// meshes or a problem, never a crash or a sanitizer report. The bytes are read as a
// glTF in a scratch folder holding two real buffers, a subfolder, a FIFO and a
// symbolic link out of it, so that uri resolution is exercised with every uri the
// fuzzer makes (seed it with glTFs naming buf.bin, tri.bin, out.bin, fifo, sub/).
#include <sys/stat.h>
#include <unistd.h>

#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <fstream>
#include <string>
#include <vector>

#include "compare/mesh_compare.h"
#include "export/gltf_reader.h"

namespace {

void write(const std::string& path, const std::string& bytes) { std::ofstream(path, std::ios::binary) << bytes; }

// The folder, made once per process: buf.bin (a triangle's 44 bytes), tri.bin (the
// same, 36 + 8), sub/buf.bin, fifo, and out.bin -> a file outside.
const orchid::InputFolders& scratch() {
  static const orchid::InputFolders folders = [] {
    char tmpl[] = "/tmp/orchid-fuzz-gltf-XXXXXX";
    const std::string dir = ::mkdtemp(tmpl) ? tmpl : "/tmp";
    const std::vector<float> p{0, 0, 0, 1, 0, 0, 0, 1, 0};
    const std::vector<std::uint16_t> i{0, 1, 2, 0};
    const std::string triangle = std::string(reinterpret_cast<const char*>(p.data()), 36) +
                                 std::string(reinterpret_cast<const char*>(i.data()), 8);
    write(dir + "/buf.bin", triangle);
    write(dir + "/tri.bin", triangle);
    ::mkdir((dir + "/sub").c_str(), 0700);
    write(dir + "/sub/buf.bin", triangle);
    write(dir + "/secret.bin", triangle);
    ::mkdir((dir + "/in").c_str(), 0700);
    ::mkfifo((dir + "/in/fifo").c_str(), 0600);
    ::symlink((dir + "/secret.bin").c_str(), (dir + "/in/out.bin").c_str());
    ::symlink("../buf.bin", (dir + "/in/up.bin").c_str());
    return orchid::InputFolders{dir, {}};
  }();
  return folders;
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace orchid;
  const std::string bytes(reinterpret_cast<const char*>(data), size);
  GltfLimits limits;  // smaller than compare's, to keep each run short; the limits are tested elsewhere
  limits.max_vertices = 1 << 16, limits.max_indices = 3 << 16, limits.max_nodes = 4096;
  for (const InputFolders& folders : {scratch(), InputFolders{}}) {
    Problems problems;
    if (auto meshes = read_gltf_meshes_from_memory(bytes, "fuzz.gltf", folders, problems, limits)) {
      std::size_t vertices = 0;
      for (const NamedMesh& m : *meshes) vertices += m.positions.size();
      if (vertices < 20000) (void)compare_meshes(*meshes, *meshes, 1e-6);
    }
    for (const Problem& p : problems.list()) (void)format_problem(p);
  }
  return 0;
}

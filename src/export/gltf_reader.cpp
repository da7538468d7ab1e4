// glTF reading with tinygltf (Debian's shared library; its header is included only here
// and in gltf_writer.cpp).
#include "export/gltf_reader.h"

#include <tiny_gltf.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstring>
#include <fstream>
#include <limits>
#include <optional>
#include <sstream>


namespace orchid {
namespace {

using Matrix = std::array<double, 16>;  // column-major, as glTF writes it

Matrix multiply(const Matrix& a, const Matrix& b) {
  Matrix m{};
  for (int c = 0; c < 4; ++c)
    for (int r = 0; r < 4; ++r)
      for (int k = 0; k < 4; ++k) m[c * 4 + r] += a[k * 4 + r] * b[c * 4 + k];
  return m;
}

Matrix local_matrix(const tinygltf::Node& node) {
  Matrix m{1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1};
  if (node.matrix.size() == 16) {
    for (int i = 0; i < 16; ++i) m[i] = node.matrix[static_cast<std::size_t>(i)];
    return m;
  }
  Matrix t = m, r = m, s = m;
  if (node.translation.size() == 3) t[12] = node.translation[0], t[13] = node.translation[1], t[14] = node.translation[2];
  if (node.rotation.size() == 4) {
    const double x = node.rotation[0], y = node.rotation[1], z = node.rotation[2], w = node.rotation[3];
    r = {1 - 2 * (y * y + z * z), 2 * (x * y + z * w), 2 * (x * z - y * w), 0,
         2 * (x * y - z * w), 1 - 2 * (x * x + z * z), 2 * (y * z + x * w), 0,
         2 * (x * z + y * w), 2 * (y * z - x * w), 1 - 2 * (x * x + y * y), 0,
         0, 0, 0, 1};
  }
  if (node.scale.size() == 3) s[0] = node.scale[0], s[5] = node.scale[1], s[10] = node.scale[2];
  return multiply(t, multiply(r, s));
}

// Reads accessor `index` as doubles, `width` per element; nullopt if it is malformed.
std::optional<std::vector<double>> read_accessor(const tinygltf::Model& model, int index, int width) {
  if (index < 0 || index >= static_cast<int>(model.accessors.size())) return std::nullopt;
  const tinygltf::Accessor& a = model.accessors[static_cast<std::size_t>(index)];
  if (a.sparse.isSparse) return std::nullopt;  // not read: refused rather than read wrong
  if (a.bufferView < 0 || a.bufferView >= static_cast<int>(model.bufferViews.size())) return std::nullopt;
  const tinygltf::BufferView& view = model.bufferViews[static_cast<std::size_t>(a.bufferView)];
  if (view.buffer < 0 || view.buffer >= static_cast<int>(model.buffers.size())) return std::nullopt;
  const std::vector<unsigned char>& data = model.buffers[static_cast<std::size_t>(view.buffer)].data;
  const int components = tinygltf::GetNumComponentsInType(static_cast<uint32_t>(a.type));
  const int size = tinygltf::GetComponentSizeInBytes(static_cast<uint32_t>(a.componentType));
  if (components != width || size <= 0) return std::nullopt;
  const std::size_t element = static_cast<std::size_t>(components * size);
  const std::size_t stride = view.byteStride ? view.byteStride : element;
  // Every element inside both the view and the buffer, checked without a sum that could
  // wrap round (a count of 2^62 must not pass for a small one).
  constexpr std::size_t kMax = std::numeric_limits<std::size_t>::max();
  if (a.byteOffset > kMax - view.byteOffset) return std::nullopt;
  const std::size_t start = view.byteOffset + a.byteOffset;
  const std::size_t end = std::min(data.size(), view.byteLength > kMax - view.byteOffset ? kMax : view.byteOffset + view.byteLength);
  if (a.count > 0 && (start > end || end - start < element || (a.count - 1) > (end - start - element) / stride))
    return std::nullopt;
  std::vector<double> out(a.count * static_cast<std::size_t>(components));
  for (std::size_t i = 0; i < a.count; ++i)
    for (int c = 0; c < components; ++c) {
      const unsigned char* p = data.data() + start + i * stride + static_cast<std::size_t>(c * size);
      double v = 0;
      switch (a.componentType) {
        case TINYGLTF_COMPONENT_TYPE_FLOAT: { float f; std::memcpy(&f, p, 4); v = f; break; }
        case TINYGLTF_COMPONENT_TYPE_UNSIGNED_INT: { uint32_t u; std::memcpy(&u, p, 4); v = u; break; }
        case TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT: { uint16_t u; std::memcpy(&u, p, 2); v = u; break; }
        case TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE: v = *p; break;
        default: return std::nullopt;
      }
      out[i * static_cast<std::size_t>(components) + static_cast<std::size_t>(c)] = v;
    }
  return out;
}

bool no_images(tinygltf::Image*, const int, std::string*, std::string*, int, int, const unsigned char*, int, void*) {
  return true;  // images are not needed to compare geometry: accept them undecoded
}

std::optional<std::vector<NamedMesh>> meshes_of(const tinygltf::Model& model, const std::string& path, Problems& problems);

}  // namespace

std::optional<std::vector<NamedMesh>> read_gltf_meshes(const std::string& path, Problems& problems) {
  std::ifstream in(path, std::ios::binary);
  if (!in) {
    problems.add({ProblemKind::CannotOpen, path, 0, 0, "", "cannot open"});
    return std::nullopt;
  }
  std::stringstream bytes;
  bytes << in.rdbuf();
  if (!in.good() && !in.eof()) {
    problems.add({ProblemKind::Io, path, 0, 0, "", "read error"});
    return std::nullopt;
  }
  const std::size_t slash = path.find_last_of('/');
  return read_gltf_meshes_from_memory(bytes.str(), path, slash == std::string::npos ? "." : path.substr(0, slash + 1),
                                      problems);
}

std::optional<std::vector<NamedMesh>> read_gltf_meshes_from_memory(const std::string& bytes, const std::string& path,
                                                                   const std::string& folder, Problems& problems) {
  tinygltf::TinyGLTF loader;
  tinygltf::Model model;
  std::string err, warn;
  loader.SetImageLoader(no_images, nullptr);
  if (folder.empty()) {
    // No folder: a buffer outside the bytes is refused rather than looked for here.
    tinygltf::FsCallbacks fs{&tinygltf::FileExists, &tinygltf::ExpandFilePath,
                             [](std::vector<unsigned char>*, std::string* e, const std::string& f, void*) {
                               if (e) *e = "external file " + f + " is not read";
                               return false;
                             },
                             &tinygltf::WriteWholeFile, nullptr};
    loader.SetFsCallbacks(fs);
  }
  const bool binary = bytes.compare(0, 4, "glTF") == 0;
  const auto* data = reinterpret_cast<const unsigned char*>(bytes.data());
  const bool ok = binary ? loader.LoadBinaryFromMemory(&model, &err, &warn, data, static_cast<unsigned int>(bytes.size()), folder)
                         : loader.LoadASCIIFromString(&model, &err, &warn, bytes.data(),
                                                      static_cast<unsigned int>(bytes.size()), folder);
  if (!ok) {
    problems.add({ProblemKind::BadInput, path, 0, 0, "", "not a glTF file tinygltf can read: " + (err.empty() ? warn : err)});
    return std::nullopt;
  }
  return meshes_of(model, path, problems);
}

namespace {

std::optional<std::vector<NamedMesh>> meshes_of(const tinygltf::Model& model, const std::string& path, Problems& problems) {
  std::vector<NamedMesh> meshes;
  bool malformed = false;
  // Depth-first through the scene, children after their parent, carrying transforms.
  std::vector<std::pair<int, Matrix>> stack;
  const Matrix identity{1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1};
  std::vector<int> roots;
  if (model.defaultScene >= 0 && model.defaultScene < static_cast<int>(model.scenes.size()))
    roots = model.scenes[static_cast<std::size_t>(model.defaultScene)].nodes;
  else
    for (const auto& scene : model.scenes) roots.insert(roots.end(), scene.nodes.begin(), scene.nodes.end());
  for (auto it = roots.rbegin(); it != roots.rend(); ++it) stack.push_back({*it, identity});
  std::size_t visited = 0;
  while (!stack.empty()) {
    if (visited++ == 100000) {  // a cycle of nodes is malformed, not a hang
      malformed = true;
      break;
    }
    auto [index, parent] = stack.back();
    stack.pop_back();
    if (index < 0 || index >= static_cast<int>(model.nodes.size())) { malformed = true; continue; }
    const tinygltf::Node& node = model.nodes[static_cast<std::size_t>(index)];
    const Matrix world = multiply(parent, local_matrix(node));
    for (auto c = node.children.rbegin(); c != node.children.rend(); ++c) stack.push_back({*c, world});
    if (node.mesh < 0 || node.mesh >= static_cast<int>(model.meshes.size())) continue;
    const tinygltf::Mesh& mesh = model.meshes[static_cast<std::size_t>(node.mesh)];
    NamedMesh out;
    out.name = !node.name.empty() ? node.name : !mesh.name.empty() ? mesh.name : "node " + std::to_string(index);
    for (const tinygltf::Primitive& prim : mesh.primitives) {
      if (prim.mode != TINYGLTF_MODE_TRIANGLES && prim.mode != -1) continue;
      auto pos = prim.attributes.find("POSITION");
      const std::optional<std::vector<double>> read = pos == prim.attributes.end() ? std::nullopt
                                                                                   : read_accessor(model, pos->second, 3);
      if (!read) { malformed = true; continue; }
      const std::vector<double>& p = *read;
      const std::size_t base = out.positions.size(), count = p.size() / 3;
      for (std::size_t i = 0; i < count; ++i) {
        const double x = p[3 * i], y = p[3 * i + 1], z = p[3 * i + 2];
        out.positions.push_back({world[0] * x + world[4] * y + world[8] * z + world[12],
                                 world[1] * x + world[5] * y + world[9] * z + world[13],
                                 world[2] * x + world[6] * y + world[10] * z + world[14]});
      }
      std::vector<double> idx;
      if (prim.indices >= 0) {
        std::optional<std::vector<double>> indices = read_accessor(model, prim.indices, 1);
        if (!indices) { malformed = true; continue; }
        idx = std::move(*indices);
      } else {
        for (std::size_t i = 0; i < count; ++i) idx.push_back(static_cast<double>(i));
      }
      for (std::size_t t = 0; t + 2 < idx.size(); t += 3) {
        if (idx[t] >= count || idx[t + 1] >= count || idx[t + 2] >= count) { malformed = true; break; }
        out.triangles.push_back({static_cast<uint32_t>(base + idx[t]), static_cast<uint32_t>(base + idx[t + 1]),
                                 static_cast<uint32_t>(base + idx[t + 2])});
      }
    }
    meshes.push_back(std::move(out));
  }
  if (malformed) {
    problems.add({ProblemKind::BadInput, path, 0, 0, "",
                  "the glTF has accessors, indices or nodes that do not fit (or sparse accessors, which "
                  "orchidc compare does not read)"});
    return std::nullopt;
  }
  return meshes;
}

}  // namespace
}  // namespace orchid

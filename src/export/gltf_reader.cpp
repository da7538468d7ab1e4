// glTF reading with tinygltf (Debian's shared library; its header is included only here
// and in gltf_writer.cpp). Files come through the one door (base/input_file.h, and
// gltf_uris.h for the files a glTF names); nodes are checked to be strict trees in one
// pass; counts are checked against GltfLimits before anything is allocated for them.
#include "export/gltf_reader.h"

#include <tiny_gltf.h>

#include <array>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <limits>
#include <optional>

#include "base/quote.h"
#include "export/gltf_json_check.h"
#include "export/gltf_uris.h"

namespace orchid {
namespace {

using Matrix = std::array<double, 16>;  // column-major, as glTF writes it
constexpr Matrix kIdentity{1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1};

Matrix multiply(const Matrix& a, const Matrix& b) {
  Matrix m{};
  for (int c = 0; c < 4; ++c)
    for (int r = 0; r < 4; ++r)
      for (int k = 0; k < 4; ++k) m[c * 4 + r] += a[k * 4 + r] * b[c * 4 + k];
  return m;
}

Matrix local_matrix(const tinygltf::Node& node) {
  Matrix m = kIdentity;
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

std::string limit_message(const std::string& what, std::size_t limit) {
  return "the glTF has more than " + std::to_string(limit) + " " + what + ", the limit";
}

std::string over_limit(const std::string& what, std::size_t count, std::size_t limit) {
  return "the glTF has " + std::to_string(count) + " " + what + ", more than the limit of " + std::to_string(limit);
}

// The bytes of accessor `index`'s elements: its view and buffer, and where they start.
struct AccessorBytes {
  const unsigned char* data = nullptr;
  std::size_t stride = 0, element = 0;
  int components = 0, size = 0, type = 0;
};

// Checks that accessor `a` (of `width` components) lies inside its view and buffer,
// without a sum or a product that could wrap round (a count of 2^62 must not pass for
// a small one). "" and `out` filled when it does, else why not.
std::string locate(const tinygltf::Model& model, const tinygltf::Accessor& a, int width, AccessorBytes& out) {
  if (a.sparse.isSparse) return "is sparse, which orchidc compare does not read";
  if (a.bufferView < 0 || a.bufferView >= static_cast<int>(model.bufferViews.size())) return "has no buffer view";
  const tinygltf::BufferView& view = model.bufferViews[static_cast<std::size_t>(a.bufferView)];
  if (view.buffer < 0 || view.buffer >= static_cast<int>(model.buffers.size())) return "has a view with no buffer";
  const std::vector<unsigned char>& data = model.buffers[static_cast<std::size_t>(view.buffer)].data;
  out.components = tinygltf::GetNumComponentsInType(static_cast<uint32_t>(a.type));
  out.size = tinygltf::GetComponentSizeInBytes(static_cast<uint32_t>(a.componentType));
  out.type = a.componentType;
  if (out.components != width || out.size <= 0) return "is not of " + std::to_string(width) + " components";
  if (out.type != TINYGLTF_COMPONENT_TYPE_FLOAT && out.type != TINYGLTF_COMPONENT_TYPE_UNSIGNED_INT &&
      out.type != TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT && out.type != TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE)
    return "has a component type orchidc compare does not read";
  out.element = static_cast<std::size_t>(out.components * out.size);
  out.stride = view.byteStride ? view.byteStride : out.element;
  constexpr std::size_t kMax = std::numeric_limits<std::size_t>::max();
  if (a.byteOffset > kMax - view.byteOffset) return "starts past its buffer";
  const std::size_t start = view.byteOffset + a.byteOffset;
  const std::size_t end =
      std::min(data.size(), view.byteLength > kMax - view.byteOffset ? kMax : view.byteOffset + view.byteLength);
  if (a.count > 0 && (start > end || end - start < out.element || (a.count - 1) > (end - start - out.element) / out.stride))
    return "has " + std::to_string(a.count) + " elements of " + std::to_string(out.element) +
           " bytes, more than its buffer view holds";
  out.data = data.data() + start;
  return "";
}

double component(const unsigned char* p, int type) {
  switch (type) {
    case TINYGLTF_COMPONENT_TYPE_FLOAT: { float f; std::memcpy(&f, p, 4); return f; }
    case TINYGLTF_COMPONENT_TYPE_UNSIGNED_INT: { uint32_t u; std::memcpy(&u, p, 4); return u; }
    case TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT: { uint16_t u; std::memcpy(&u, p, 2); return u; }
    case TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE: return *p;
    default: return std::numeric_limits<double>::quiet_NaN();
  }
}

// The meshes of a model, node by node, within the limits. Any failure stops the walk
// with one message in `failure`.
class MeshWalk {
 public:
  MeshWalk(const tinygltf::Model& model, const GltfLimits& limits) : model_(model), limits_(limits) {}
  bool check_trees();
  bool walk_scene(const std::vector<int>& roots, int scene);
  std::vector<NamedMesh> meshes;
  std::string failure;

 private:
  bool fail(std::string why) {
    failure = std::move(why);
    return false;
  }
  bool read_node(int index, const Matrix& world);
  bool read_primitive(const tinygltf::Primitive& prim, const Matrix& world, NamedMesh& out);
  std::optional<std::vector<double>> read_accessor(int index, int width, std::size_t& budget, const char* what);
  const tinygltf::Model& model_;
  const GltfLimits& limits_;
  std::vector<int> parent_, stamp_;  // each node's one parent (-1: a root); the last scene that reached it
  std::size_t visits_ = 0, primitives_ = 0, vertices_left_ = 0, indices_left_ = 0;
};

// glTF nodes form disjoint strict trees (glTF 2.0 section 3.5.3): no node is its own
// child, none has two parents, every child is a node. Checked in one pass over the
// children, so that a cycle or a node shared by many is refused at once, not unrolled.
bool MeshWalk::check_trees() {
  const std::size_t n = model_.nodes.size();
  if (n > limits_.max_nodes) return fail(over_limit("nodes", n, limits_.max_nodes));
  parent_.assign(n, -1);
  stamp_.assign(n, -1);
  vertices_left_ = limits_.max_vertices, indices_left_ = limits_.max_indices;
  for (std::size_t i = 0; i < n; ++i)
    for (const int c : model_.nodes[i].children) {
      const std::string node = "malformed glTF: node " + std::to_string(i);
      if (c < 0 || static_cast<std::size_t>(c) >= n) return fail(node + " has child " + std::to_string(c) + ", which is not a node");
      if (static_cast<std::size_t>(c) == i) return fail(node + " is its own child");
      if (parent_[static_cast<std::size_t>(c)] >= 0)
        return fail("malformed glTF: node " + std::to_string(c) + " has two parents, nodes " +
                    std::to_string(parent_[static_cast<std::size_t>(c)]) + " and " + std::to_string(i));
      parent_[static_cast<std::size_t>(c)] = static_cast<int>(i);
    }
  return true;
}

// Depth first from the scene's roots, children after their parent, carrying transforms.
bool MeshWalk::walk_scene(const std::vector<int>& roots, int scene) {
  const std::string in_scene = "malformed glTF: scene " + std::to_string(scene);
  std::vector<std::pair<int, Matrix>> stack;
  for (auto it = roots.rbegin(); it != roots.rend(); ++it) {
    if (*it < 0 || static_cast<std::size_t>(*it) >= model_.nodes.size())
      return fail(in_scene + " lists node " + std::to_string(*it) + ", which is not a node");
    if (parent_[static_cast<std::size_t>(*it)] >= 0)
      return fail(in_scene + " lists node " + std::to_string(*it) + ", a child of node " +
                  std::to_string(parent_[static_cast<std::size_t>(*it)]) + ", as a root");
    stack.push_back({*it, kIdentity});
  }
  while (!stack.empty()) {
    const auto [index, parent] = stack.back();
    stack.pop_back();
    int& stamp = stamp_[static_cast<std::size_t>(index)];
    if (stamp == scene) return fail(in_scene + " reaches node " + std::to_string(index) + " twice");
    stamp = scene;
    if (++visits_ > limits_.max_nodes) return fail(limit_message("node visits in its scenes", limits_.max_nodes));
    const tinygltf::Node& node = model_.nodes[static_cast<std::size_t>(index)];
    const Matrix world = multiply(parent, local_matrix(node));
    for (auto c = node.children.rbegin(); c != node.children.rend(); ++c) stack.push_back({*c, world});
    if (!read_node(index, world)) return false;
  }
  return true;
}

bool MeshWalk::read_node(int index, const Matrix& world) {
  const tinygltf::Node& node = model_.nodes[static_cast<std::size_t>(index)];
  if (node.mesh < 0 || node.mesh >= static_cast<int>(model_.meshes.size())) return true;
  const tinygltf::Mesh& mesh = model_.meshes[static_cast<std::size_t>(node.mesh)];
  NamedMesh out;
  out.name = !node.name.empty() ? node.name : !mesh.name.empty() ? mesh.name : "node " + std::to_string(index);
  for (const tinygltf::Primitive& prim : mesh.primitives) {
    if (prim.mode != TINYGLTF_MODE_TRIANGLES && prim.mode != -1) continue;
    if (++primitives_ > limits_.max_primitives) return fail(limit_message("triangle primitives", limits_.max_primitives));
    if (!read_primitive(prim, world, out)) return false;
  }
  meshes.push_back(std::move(out));
  return true;
}

bool MeshWalk::read_primitive(const tinygltf::Primitive& prim, const Matrix& world, NamedMesh& out) {
  const auto pos = prim.attributes.find("POSITION");
  if (pos == prim.attributes.end()) return fail("malformed glTF: a triangle primitive has no POSITION");
  const std::optional<std::vector<double>> p = read_accessor(pos->second, 3, vertices_left_, "vertices");
  if (!p) return false;
  const std::size_t base = out.positions.size(), count = p->size() / 3;
  for (std::size_t i = 0; i < count; ++i) {
    const double x = (*p)[3 * i], y = (*p)[3 * i + 1], z = (*p)[3 * i + 2];
    if (!std::isfinite(x) || !std::isfinite(y) || !std::isfinite(z))  // glTF 2.0 section 3.6.2.1: no NaN, no infinity
      return fail("malformed glTF: accessor " + std::to_string(pos->second) + " has a position that is not a finite number");
    out.positions.push_back({world[0] * x + world[4] * y + world[8] * z + world[12],
                             world[1] * x + world[5] * y + world[9] * z + world[13],
                             world[2] * x + world[6] * y + world[10] * z + world[14]});
  }
  std::vector<double> idx;
  if (prim.indices >= 0) {
    std::optional<std::vector<double>> indices = read_accessor(prim.indices, 1, indices_left_, "indices");
    if (!indices) return false;
    idx = std::move(*indices);
  } else {
    for (std::size_t i = 0; i < count; ++i) idx.push_back(static_cast<double>(i));
  }
  for (std::size_t t = 0; t + 2 < idx.size(); t += 3) {
    if (idx[t] >= count || idx[t + 1] >= count || idx[t + 2] >= count)
      return fail("malformed glTF: accessor " + std::to_string(prim.indices) + " has an index past the " +
                  std::to_string(count) + " vertices of its primitive");
    out.triangles.push_back({static_cast<uint32_t>(base + idx[t]), static_cast<uint32_t>(base + idx[t + 1]),
                             static_cast<uint32_t>(base + idx[t + 2])});
  }
  return true;
}

// Reads accessor `index` as doubles, `width` per element, taking its count from `budget`.
std::optional<std::vector<double>> MeshWalk::read_accessor(int index, int width, std::size_t& budget, const char* what) {
  const std::string name = "accessor " + std::to_string(index);
  if (index < 0 || index >= static_cast<int>(model_.accessors.size()))
    return fail("malformed glTF: " + name + " is not there"), std::nullopt;
  const tinygltf::Accessor& a = model_.accessors[static_cast<std::size_t>(index)];
  AccessorBytes at;
  if (std::string why = locate(model_, a, width, at); !why.empty()) return fail("malformed glTF: " + name + " " + why), std::nullopt;
  const std::size_t limit = what[0] == 'v' ? limits_.max_vertices : limits_.max_indices;
  if (a.count > budget) return fail(limit_message(what, limit) + " (" + name + " alone has " + std::to_string(a.count) + ")"), std::nullopt;
  budget -= a.count;
  std::vector<double> out(a.count * static_cast<std::size_t>(at.components));
  for (std::size_t i = 0; i < a.count; ++i)
    for (int c = 0; c < at.components; ++c)
      out[i * static_cast<std::size_t>(at.components) + static_cast<std::size_t>(c)] =
          component(at.data + i * at.stride + static_cast<std::size_t>(c * at.size), at.type);
  return out;
}

bool no_images(tinygltf::Image*, const int, std::string*, std::string*, int, int, const unsigned char*, int, void*) {
  return true;  // images are not needed to compare geometry: accept them undecoded
}

// A GLB's chunks inside its bytes: tinygltf 2.7 lets the BIN chunk's data run 8 bytes
// past the length it checks, so that is checked here first. "" when they fit.
std::string glb_refusal(const std::string& bytes) {
  if (bytes.size() < 20) return "";  // tinygltf refuses it itself
  auto u32 = [&](std::size_t at) {
    std::uint32_t v;
    std::memcpy(&v, bytes.data() + at, 4);
    return static_cast<std::uint64_t>(v);
  };
  const std::uint64_t length = std::min<std::uint64_t>(u32(8), bytes.size()), json_end = 20 + u32(12);
  if (json_end + 8 > length) return "";  // no BIN chunk (or a JSON chunk tinygltf refuses)
  if (json_end + 8 + u32(json_end) > length)
    return "malformed glTF: the GLB's BIN chunk of " + std::to_string(u32(json_end)) + " bytes runs past its end";
  return "";
}

// Why the glTF's JSON (a GLB's first chunk) is refused before tinygltf parses it.
std::string json_refusal(const std::string& bytes, bool binary, const GltfLimits& gltf) {
  GltfJsonLimits limits;
  limits.max_nodes = gltf.max_nodes, limits.max_vertices = gltf.max_vertices, limits.max_indices = gltf.max_indices;
  if (!binary) return gltf_json_refusal(bytes.data(), bytes.size(), limits);
  if (bytes.size() < 20) return "";
  std::uint32_t length;
  std::memcpy(&length, bytes.data() + 12, 4);
  return gltf_json_refusal(bytes.data() + 20, std::min<std::size_t>(length, bytes.size() - 20), limits);
}

// tinygltf's message, on one line and cut.
std::string tinygltf_says(const std::string& err, const std::string& warn) {
  std::string text = err.empty() ? warn : err;
  while (!text.empty() && text.back() == '\n') text.pop_back();
  return printable(text, 200);
}

}  // namespace

std::optional<std::vector<NamedMesh>> read_gltf_meshes(const std::string& path, Problems& problems,
                                                       const std::vector<std::string>& assets, const GltfLimits& limits) {
  const std::optional<std::string> bytes = read_input_file(path, limits.max_bytes, problems);
  if (!bytes) return std::nullopt;
  return read_gltf_meshes_from_memory(*bytes, path, folders_of(path, assets), problems, limits);
}

std::optional<std::vector<NamedMesh>> read_gltf_meshes_from_memory(const std::string& bytes, const std::string& path,
                                                                   const InputFolders& folders, Problems& problems,
                                                                   const GltfLimits& limits) {
  auto refuse = [&](std::string message) -> std::optional<std::vector<NamedMesh>> {
    problems.add({ProblemKind::BadInput, path, 0, 0, "", std::move(message)});
    return std::nullopt;
  };
  if (bytes.size() > limits.max_bytes) return refuse(over_limit("bytes", bytes.size(), limits.max_bytes));
  const bool binary = bytes.compare(0, 4, "glTF") == 0;
  if (std::string why = binary ? glb_refusal(bytes) : ""; !why.empty()) return refuse(why);
  if (std::string why = json_refusal(bytes, binary, limits); !why.empty()) return refuse(why);
  GltfUriReader files{folders, path, limits.max_bytes - bytes.size(), {}};
  tinygltf::TinyGLTF loader;
  loader.SetImageLoader(no_images, nullptr);
  loader.SetFsCallbacks({&gltf_uri_exists, &gltf_uri_expand, &gltf_uri_read, &tinygltf::WriteWholeFile, &files});
  tinygltf::Model model;
  std::string err, warn;
  const auto* data = reinterpret_cast<const unsigned char*>(bytes.data());
  const auto size = static_cast<unsigned int>(bytes.size());
  // An empty base folder: each uri reaches gltf_uri_read as the glTF spells it.
  const bool ok = binary ? loader.LoadBinaryFromMemory(&model, &err, &warn, data, size, "")
                         : loader.LoadASCIIFromString(&model, &err, &warn, bytes.data(), size, "");
  if (!files.problems.empty()) {  // a refused uri, even one tinygltf only warns about (an image)
    for (const Problem& p : files.problems.list()) problems.add(p);
    return std::nullopt;
  }
  if (!ok) return refuse("not a glTF file tinygltf can read: " + tinygltf_says(err, warn));
  MeshWalk walk(model, limits);
  bool walked = walk.check_trees();
  if (model.defaultScene >= 0 && model.defaultScene < static_cast<int>(model.scenes.size()))
    walked = walked && walk.walk_scene(model.scenes[static_cast<std::size_t>(model.defaultScene)].nodes, model.defaultScene);
  else
    for (std::size_t s = 0; walked && s < model.scenes.size(); ++s)
      walked = walk.walk_scene(model.scenes[s].nodes, static_cast<int>(s));
  if (!walked) return refuse(walk.failure);
  return std::move(walk.meshes);
}

}  // namespace orchid

// glTF writer with tinygltf (Debian's shared library; this is the one translation unit
// that includes its header).
#include "export/gltf_writer.h"

#include <tiny_gltf.h>

#include <cstring>
#include <limits>
#include <sstream>
#include <stdexcept>

#include "version.h"

namespace orchid {
namespace {

// Appends raw bytes to the buffer, 4-byte aligned, and returns a view of them.
int add_view(tinygltf::Model& model, const void* data, std::size_t bytes, int target) {
  std::vector<unsigned char>& buffer = model.buffers[0].data;
  while (buffer.size() % 4) buffer.push_back(0);
  tinygltf::BufferView view;
  view.buffer = 0;
  view.byteOffset = buffer.size();
  view.byteLength = bytes;
  view.target = target;
  const auto* p = static_cast<const unsigned char*>(data);
  buffer.insert(buffer.end(), p, p + bytes);
  model.bufferViews.push_back(view);
  return static_cast<int>(model.bufferViews.size() - 1);
}

template <std::size_t N>
int add_float_accessor(tinygltf::Model& model, const std::vector<std::array<float, N>>& values, int type,
                       bool bounds) {
  tinygltf::Accessor accessor;
  accessor.bufferView = add_view(model, values.data(), values.size() * sizeof(values[0]), TINYGLTF_TARGET_ARRAY_BUFFER);
  accessor.componentType = TINYGLTF_COMPONENT_TYPE_FLOAT;
  accessor.count = values.size();
  accessor.type = type;
  if (bounds) {
    // The validator checks these against the stored floats, so take them from those.
    accessor.minValues.assign(N, std::numeric_limits<double>::infinity());
    accessor.maxValues.assign(N, -std::numeric_limits<double>::infinity());
    for (const auto& v : values)
      for (std::size_t i = 0; i < N; ++i) {
        accessor.minValues[i] = std::min(accessor.minValues[i], static_cast<double>(v[i]));
        accessor.maxValues[i] = std::max(accessor.maxValues[i], static_cast<double>(v[i]));
      }
  }
  model.accessors.push_back(accessor);
  return static_cast<int>(model.accessors.size() - 1);
}

int add_indices(tinygltf::Model& model, const std::vector<Triangle>& triangles, std::size_t vertex_count) {
  tinygltf::Accessor accessor;
  accessor.count = triangles.size() * 3;
  accessor.type = TINYGLTF_TYPE_SCALAR;
  if (vertex_count <= 0xFFFF) {
    std::vector<std::uint16_t> idx;
    idx.reserve(accessor.count);
    for (const Triangle& t : triangles)
      for (std::uint32_t i : t) idx.push_back(static_cast<std::uint16_t>(i));
    accessor.componentType = TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT;
    accessor.bufferView = add_view(model, idx.data(), idx.size() * 2, TINYGLTF_TARGET_ELEMENT_ARRAY_BUFFER);
  } else {
    accessor.componentType = TINYGLTF_COMPONENT_TYPE_UNSIGNED_INT;
    accessor.bufferView =
        add_view(model, triangles.data(), triangles.size() * sizeof(Triangle), TINYGLTF_TARGET_ELEMENT_ARRAY_BUFFER);
  }
  model.accessors.push_back(accessor);
  return static_cast<int>(model.accessors.size() - 1);
}

tinygltf::Value extras_for(const Part& part) {
  tinygltf::Value::Object orchid;
  orchid["kind"] = tinygltf::Value(std::string(kind_name(part.kind)));
  orchid["layer"] = tinygltf::Value(part.layer);
  // The fold axes of the analysis and the creases, in document units on the canvas (the
  // sketch as drawn). tinygltf writes an empty array as null, so a part without axes has
  // no key.
  tinygltf::Value::Array axes;
  for (const FoldAxis& a : fold_sites(part).axes) {
    tinygltf::Value::Object axis;
    axis["kind"] = tinygltf::Value(std::string(axis_kind_name(a.kind)));
    axis["from"] = tinygltf::Value(tinygltf::Value::Array{tinygltf::Value(a.from.x), tinygltf::Value(a.from.y)});
    axis["to"] = tinygltf::Value(tinygltf::Value::Array{tinygltf::Value(a.to.x), tinygltf::Value(a.to.y)});
    axes.push_back(tinygltf::Value(axis));
  }
  if (!axes.empty()) orchid["fold_axes"] = tinygltf::Value(axes);
  tinygltf::Value::Object extras;
  extras["orchid"] = tinygltf::Value(orchid);
  return tinygltf::Value(extras);
}

}  // namespace

std::optional<std::string> write_gltf(const Flower& flower, GltfContainer container, Problems& problems) {
  tinygltf::Model model;
  model.asset.version = "2.0";
  model.asset.generator = std::string("orchidc ") + kOrchidVersion;
  model.buffers.emplace_back();
  const double scale = metres_per_unit(flower.units);

  tinygltf::Node root;
  root.name = flower.name;
  for (const Part& part : flower.parts) {
    const Mesh3& m = part.mesh;
    std::vector<std::array<float, 3>> positions, normals;
    std::vector<std::array<float, 2>> uvs;
    positions.reserve(m.positions.size());
    for (const Vec3& p : m.positions)
      positions.push_back({static_cast<float>(p.x * scale), static_cast<float>(p.y * scale), static_cast<float>(p.z * scale)});
    for (const Vec3& n : m.normals) {
      const Vec3 u = normalized(n);
      normals.push_back({static_cast<float>(u.x), static_cast<float>(u.y), static_cast<float>(u.z)});
    }
    for (const Vec2& t : m.uvs) uvs.push_back({static_cast<float>(t.x), static_cast<float>(t.y)});

    tinygltf::Primitive primitive;
    primitive.mode = TINYGLTF_MODE_TRIANGLES;
    primitive.attributes["POSITION"] = add_float_accessor(model, positions, TINYGLTF_TYPE_VEC3, true);
    primitive.attributes["NORMAL"] = add_float_accessor(model, normals, TINYGLTF_TYPE_VEC3, false);
    primitive.attributes["TEXCOORD_0"] = add_float_accessor(model, uvs, TINYGLTF_TYPE_VEC2, false);
    primitive.indices = add_indices(model, m.triangles, m.positions.size());

    tinygltf::Material material;
    material.name = part.id;
    material.doubleSided = true;
    material.pbrMetallicRoughness.baseColorFactor = {part.material.color.r, part.material.color.g,
                                                     part.material.color.b, 1.0};
    material.pbrMetallicRoughness.metallicFactor = 0.0;
    material.pbrMetallicRoughness.roughnessFactor = 0.6;
    model.materials.push_back(material);
    primitive.material = static_cast<int>(model.materials.size() - 1);

    tinygltf::Mesh mesh;
    mesh.name = part.id;
    mesh.primitives.push_back(primitive);
    model.meshes.push_back(mesh);

    tinygltf::Node node;
    node.name = part.id;
    node.mesh = static_cast<int>(model.meshes.size() - 1);
    node.extras = extras_for(part);
    model.nodes.push_back(node);
    root.children.push_back(static_cast<int>(model.nodes.size() - 1));
  }
  model.nodes.push_back(root);
  tinygltf::Scene scene;
  scene.name = flower.name;
  scene.nodes.push_back(static_cast<int>(model.nodes.size() - 1));
  model.scenes.push_back(scene);
  model.defaultScene = 0;
  model.buffers[0].data.resize((model.buffers[0].data.size() + 3) / 4 * 4, 0);

  // tinygltf says false, or its JSON library throws (text that is not UTF-8): either is
  // orchidc's fault, since the reader admits only valid text.
  std::ostringstream out;
  tinygltf::TinyGLTF writer;
  std::string why = "tinygltf could not serialise the model";
  try {
    if (writer.WriteGltfSceneToStream(&model, out, /*prettyPrint=*/container == GltfContainer::Text,
                                      /*writeBinary=*/container == GltfContainer::Binary))
      return out.str();
  } catch (const std::exception& e) {
    why += std::string(": ") + e.what();
  }
  problems.add({ProblemKind::ToolFailed, "", 0, 0, "", why + " (a bug in orchidc, please report it)"});
  return std::nullopt;
}

}  // namespace orchid

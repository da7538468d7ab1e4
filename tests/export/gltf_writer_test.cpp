#include "export/gltf_writer.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstring>

#include <nlohmann/json.hpp>

#include "document/read_document.h"
#include "written.h"

namespace orchid {
namespace {

Flower sample_flower() {
  Problems problems;
  auto doc = read_document(SourceFile("f.json", R"({"format": "orchid/1", "name": "pair", "units": "cm",
    "components": [
      {"id": "left", "kind": "petal", "outline": [[-4, 0], [-1, 0], [-1, 2], [-4, 2]], "material": {"color": "#ffffff"}},
      {"id": "right", "kind": "sepal", "outline": [[1, 0], [4, 0], [4, 2], [1, 2]]}]})"),
                           problems);
  auto flower = build_flower(*doc, problems);
  return *flower;
}

TEST(WriteGltf, HasARootNodeAndANodeMeshAndMaterialPerPart) {
  const auto j = nlohmann::json::parse(test::written_gltf(sample_flower(), GltfContainer::Text));
  EXPECT_EQ(j["asset"]["version"], "2.0");
  ASSERT_EQ(j["scenes"].size(), 1u);
  const auto& root = j["nodes"][j["scenes"][0]["nodes"][0].get<int>()];
  EXPECT_EQ(root["name"], "pair");
  ASSERT_EQ(root["children"].size(), 2u);
  const auto& left = j["nodes"][root["children"][0].get<int>()];
  EXPECT_EQ(left["name"], "left");
  EXPECT_EQ(j["meshes"][left["mesh"].get<int>()]["name"], "left");
  EXPECT_EQ(left["extras"]["orchid"]["kind"], "petal");
  EXPECT_EQ(left["extras"]["orchid"]["layer"], 1);
  const auto& axes = left["extras"]["orchid"]["fold_axes"];  // a rectangle: the default axis of Fig. 10
  ASSERT_TRUE(axes.is_array());
  ASSERT_EQ(axes.size(), 1u);
  EXPECT_EQ(axes[0]["kind"], "default");
  EXPECT_EQ(axes[0]["from"].size(), 2u);
  const auto& prim = j["meshes"][left["mesh"].get<int>()]["primitives"][0];
  for (const char* a : {"POSITION", "NORMAL", "TEXCOORD_0"}) EXPECT_TRUE(prim["attributes"].contains(a)) << a;
  EXPECT_TRUE(prim.contains("indices"));
  const auto& material = j["materials"][prim["material"].get<int>()];
  EXPECT_EQ(material["doubleSided"], true);
  // White is glTF's default base colour, which tinygltf leaves out; the sepal's is written.
  EXPECT_FALSE(material["pbrMetallicRoughness"].contains("baseColorFactor"));
  EXPECT_EQ(material["pbrMetallicRoughness"]["metallicFactor"], 0.0);
  const auto& right = j["nodes"][root["children"][1].get<int>()];
  const auto& right_prim = j["meshes"][right["mesh"].get<int>()]["primitives"][0];
  EXPECT_EQ(j["materials"][right_prim["material"].get<int>()]["pbrMetallicRoughness"]["baseColorFactor"].size(), 4u);
}

TEST(WriteGltf, WritesMetres) {
  const auto j = nlohmann::json::parse(test::written_gltf(sample_flower(), GltfContainer::Text));
  const auto& root = j["nodes"][j["scenes"][0]["nodes"][0].get<int>()];
  const auto& left = j["nodes"][root["children"][0].get<int>()];
  const auto& prim = j["meshes"][left["mesh"].get<int>()]["primitives"][0];
  const auto& pos = j["accessors"][prim["attributes"]["POSITION"].get<int>()];
  // The left petal spans x from -4 cm to -1 cm; snapped, its right edge touches the head.
  EXPECT_NEAR(pos["min"][0].get<double>(), -0.03, 1e-7);
  EXPECT_NEAR(pos["max"][0].get<double>(), 0.0, 1e-7);
  EXPECT_NEAR(pos["max"][1].get<double>(), 0.02, 1e-7);
}

TEST(WriteGltf, WritesAGlbContainer) {
  const std::string glb = test::written_gltf(sample_flower(), GltfContainer::Binary);
  ASSERT_GE(glb.size(), 20u);
  EXPECT_EQ(glb.substr(0, 4), "glTF");
  std::uint32_t version = 0, total = 0;
  std::memcpy(&version, glb.data() + 4, 4);
  std::memcpy(&total, glb.data() + 8, 4);
  EXPECT_EQ(version, 2u);
  EXPECT_EQ(total, glb.size());
  EXPECT_EQ(glb.size() % 4, 0u);
}

TEST(WriteGltf, GivesTheSameBytesEveryTime) {
  EXPECT_EQ(test::written_gltf(sample_flower(), GltfContainer::Text), test::written_gltf(sample_flower(), GltfContainer::Text));
  EXPECT_EQ(test::written_gltf(sample_flower(), GltfContainer::Binary), test::written_gltf(sample_flower(), GltfContainer::Binary));
}

TEST(WriteGltf, TextTinygltfCannotWriteIsAProblemNotAnException) {
  Flower flower = sample_flower();
  flower.name = "not \xff UTF-8";  // the reader never admits it; the JSON library throws on it
  Problems problems;
  EXPECT_FALSE(write_gltf(flower, GltfContainer::Text, problems));
  ASSERT_EQ(problems.size(), 1u);
  EXPECT_EQ(problems.worst(), ProblemKind::ToolFailed);
  EXPECT_NE(problems.list()[0].message.find("tinygltf could not serialise the model"), std::string::npos);
}

}  // namespace
}  // namespace orchid

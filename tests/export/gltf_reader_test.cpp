// Reading glTF back: what the writer wrote comes back exactly; a file that is cut
// short, not glTF, or whose indices and accessors do not fit is refused with a problem
// that names it.
#include "export/gltf_reader.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstring>
#include <fstream>
#include <functional>
#include <limits>
#include <optional>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "document/read_document.h"
#include "export/gltf_writer.h"
#include "written.h"

namespace orchid {
namespace {

Flower two_parts() {
  Problems problems;
  auto doc = read_document(SourceFile("f.json", R"({"format": "orchid/1", "name": "pair", "units": "cm",
    "components": [
      {"id": "left", "kind": "petal", "outline": [[-4, 0], [-1, 0], [-1, 2], [-4, 2]]},
      {"id": "right", "kind": "sepal", "outline": [[1, 0], [4, 0], [3, 2.5], [1, 2]]}]})"),
                           problems);
  return *build_flower(*doc, problems);
}

std::string base64(const std::string& bytes) {
  static const char* digits = "ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789+/";
  std::string out;
  for (std::size_t i = 0; i < bytes.size(); i += 3) {
    const std::size_t n = std::min<std::size_t>(3, bytes.size() - i);
    std::uint32_t v = 0;
    for (std::size_t k = 0; k < 3; ++k) v = v << 8 | (k < n ? static_cast<unsigned char>(bytes[i + k]) : 0u);
    for (std::size_t k = 0; k < 4; ++k) out += k <= n ? digits[(v >> (18 - 6 * k)) & 63] : '=';
  }
  return out;
}

template <typename T>
void append(std::string& buffer, const std::vector<T>& values) {
  buffer.append(reinterpret_cast<const char*>(values.data()), values.size() * sizeof(T));
}

// A hand-made glTF of one node "tri" with one triangle: float positions in buffer view
// 0 and unsigned short indices in view 1. `edit` changes it before it is written.
std::string one_triangle(const std::function<void(nlohmann::json&)>& edit = {},
                         std::vector<std::uint16_t> indices = {0, 1, 2}) {
  std::string buffer;
  append(buffer, std::vector<float>{0, 0, 0, 1, 0, 0, 0, 1, 0});
  append(buffer, indices);
  while (buffer.size() % 4) buffer += '\0';
  nlohmann::json j = {
      {"asset", {{"version", "2.0"}}},
      {"buffers", {{{"byteLength", buffer.size()}, {"uri", "data:application/octet-stream;base64," + base64(buffer)}}}},
      {"bufferViews",
       {{{"buffer", 0}, {"byteOffset", 0}, {"byteLength", 36}},
        {{"buffer", 0}, {"byteOffset", 36}, {"byteLength", 2 * indices.size()}}}},
      {"accessors",
       {{{"bufferView", 0},
         {"componentType", 5126},
         {"count", 3},
         {"type", "VEC3"},
         {"min", {0, 0, 0}},
         {"max", {1, 1, 0}}},
        {{"bufferView", 1}, {"componentType", 5123}, {"count", indices.size()}, {"type", "SCALAR"}}}},
      {"meshes", {{{"name", "tri-mesh"}, {"primitives", {{{"attributes", {{"POSITION", 0}}}, {"indices", 1}}}}}}},
      {"nodes", {{{"name", "tri"}, {"mesh", 0}}}},
      {"scenes", {{{"nodes", {0}}}}},
      {"scene", 0},
  };
  if (edit) edit(j);
  return j.dump();
}

std::optional<std::vector<NamedMesh>> read(const std::string& bytes, Problems& problems) {
  return read_gltf_meshes_from_memory(bytes, "t.gltf", {}, problems);
}

// Refused, with one BadInput problem naming the file whose message contains `says`.
void expect_refused(const std::string& bytes, const std::string& says) {
  Problems problems;
  EXPECT_FALSE(read(bytes, problems).has_value());
  ASSERT_EQ(problems.list().size(), 1u);
  const Problem& p = problems.list()[0];
  EXPECT_EQ(p.kind, ProblemKind::BadInput);
  EXPECT_EQ(p.file, "t.gltf");
  EXPECT_NE(p.message.find(says), std::string::npos) << p.message;
}

void expect_same_as_flower(const std::vector<NamedMesh>& meshes, const Flower& flower) {
  ASSERT_EQ(meshes.size(), flower.parts.size());  // the root node has no mesh
  const double scale = metres_per_unit(flower.units);
  for (std::size_t i = 0; i < meshes.size(); ++i) {
    const Mesh3& m = flower.parts[i].mesh;
    EXPECT_EQ(meshes[i].name, flower.parts[i].id);
    ASSERT_EQ(meshes[i].positions.size(), m.positions.size());
    for (std::size_t v = 0; v < m.positions.size(); ++v) {
      // Exactly the floats written: no transform, no rounding on the way back.
      EXPECT_EQ(meshes[i].positions[v].x, static_cast<float>(m.positions[v].x * scale));
      EXPECT_EQ(meshes[i].positions[v].y, static_cast<float>(m.positions[v].y * scale));
      EXPECT_EQ(meshes[i].positions[v].z, static_cast<float>(m.positions[v].z * scale));
    }
    EXPECT_EQ(meshes[i].triangles, m.triangles);
  }
}

TEST(ReadGltf, ReadsBackWhatTheWriterWroteExactly) {
  const Flower flower = two_parts();
  Problems problems;
  const auto meshes = read(test::written_gltf(flower, GltfContainer::Text), problems);
  ASSERT_TRUE(meshes.has_value());
  EXPECT_TRUE(problems.empty());
  expect_same_as_flower(*meshes, flower);
}

TEST(ReadGltf, ReadsBackAGlbExactly) {
  const Flower flower = two_parts();
  Problems problems;
  const auto meshes = read_gltf_meshes_from_memory(test::written_gltf(flower, GltfContainer::Binary), "t.glb", {}, problems);
  ASSERT_TRUE(meshes.has_value());
  expect_same_as_flower(*meshes, flower);
}

TEST(ReadGltf, ReadsAFileFromDisk) {
  const Flower flower = two_parts();
  const std::string path = ::testing::TempDir() + "gltf_reader_test.glb";
  {
    std::ofstream out(path, std::ios::binary);
    out << test::written_gltf(flower, GltfContainer::Binary);
  }
  Problems problems;
  const auto meshes = read_gltf_meshes(path, problems);
  std::remove(path.c_str());
  ASSERT_TRUE(meshes.has_value());
  expect_same_as_flower(*meshes, flower);
}

TEST(ReadGltf, AMissingFileCannotBeOpened) {
  Problems problems;
  const std::string path = ::testing::TempDir() + "no-such-file.glb";
  EXPECT_FALSE(read_gltf_meshes(path, problems).has_value());
  ASSERT_EQ(problems.list().size(), 1u);
  EXPECT_EQ(problems.list()[0].kind, ProblemKind::CannotOpen);
  EXPECT_EQ(problems.list()[0].file, path);
  EXPECT_EQ(format_problem(problems.list()[0]), path + ": error: cannot open: No such file or directory");
}

TEST(ReadGltf, ReadsAHandMadeTriangle) {
  Problems problems;
  const auto meshes = read(one_triangle(), problems);
  ASSERT_TRUE(meshes.has_value()) << (problems.empty() ? "" : problems.list()[0].message);
  ASSERT_EQ(meshes->size(), 1u);
  EXPECT_EQ((*meshes)[0].name, "tri");
  ASSERT_EQ((*meshes)[0].positions.size(), 3u);
  EXPECT_EQ((*meshes)[0].positions[1].x, 1.0);
  EXPECT_EQ((*meshes)[0].positions[2].y, 1.0);
  EXPECT_EQ((*meshes)[0].triangles, (std::vector<Triangle>{{0, 1, 2}}));
}

TEST(ReadGltf, RefusesAGlbCutShort) {
  const std::string glb = test::written_gltf(two_parts(), GltfContainer::Binary);
  for (std::size_t keep : {glb.size() - 4, glb.size() / 2, std::size_t{20}, std::size_t{4}}) {
    SCOPED_TRACE(keep);
    expect_refused(glb.substr(0, keep), "");  // by tinygltf, or by the check of the BIN chunk before it
  }
}

TEST(ReadGltf, RefusesJsonCutShort) {
  const std::string gltf = test::written_gltf(two_parts(), GltfContainer::Text);
  expect_refused(gltf.substr(0, gltf.size() / 2), "not a glTF file tinygltf can read: ");
}

TEST(ReadGltf, RefusesWhatIsNotGltf) {
  expect_refused("", "not a glTF file tinygltf can read");
  expect_refused("{\"asset\": 3}", "not a glTF file tinygltf can read");
  expect_refused("glTF but not really", "not a glTF file tinygltf can read");
}

const char* kDoesNotFit = "malformed glTF: ";

TEST(ReadGltf, RefusesAnAccessorLongerThanItsView) {
  expect_refused(one_triangle([](nlohmann::json& j) { j["accessors"][0]["count"] = 4; }), kDoesNotFit);
  // The view itself fits the buffer; the accessor starts too late in it.
  expect_refused(one_triangle([](nlohmann::json& j) { j["accessors"][0]["byteOffset"] = 4; }), kDoesNotFit);
}

TEST(ReadGltf, RefusesAHugeAccessorWithoutTryingToReadIt) {
  // Counts whose byte length wraps round 2^64 to a few bytes: refused by the limit on
  // vertices before tinygltf reads the file, and, with no limit, by the bounds check.
  GltfLimits unlimited;
  unlimited.max_vertices = unlimited.max_indices = std::numeric_limits<std::size_t>::max();
  for (std::uint64_t count : {1ull << 62, 0x5555555555555556ull}) {
    SCOPED_TRACE(count);
    const std::string positions = one_triangle([count](nlohmann::json& j) { j["accessors"][0]["count"] = count; });
    expect_refused(positions, "the glTF has more than 1048576 vertices, the limit (accessor 0 alone has " +
                                  std::to_string(count) + ")");
    expect_refused(one_triangle([count](nlohmann::json& j) { j["accessors"][1]["count"] = count; }), "");
    Problems problems;
    EXPECT_FALSE(read_gltf_meshes_from_memory(positions, "t.gltf", {}, problems, unlimited));
    ASSERT_EQ(problems.size(), 1u);
    EXPECT_EQ(problems.list()[0].message, "malformed glTF: accessor 0 has " + std::to_string(count) +
                                              " elements of 12 bytes, more than its buffer view holds");
  }
}

TEST(ReadGltf, RefusesAnIndexPastTheVertices) { expect_refused(one_triangle({}, {0, 1, 3}), kDoesNotFit); }

TEST(ReadGltf, RefusesAccessorsOfTheWrongShape) {
  expect_refused(one_triangle([](nlohmann::json& j) { j["meshes"][0]["primitives"][0]["attributes"]["POSITION"] = 1; }),
                 kDoesNotFit);  // scalars are not positions
  // tinygltf itself refuses an accessor that is not there; orchidc need not say it again.
  expect_refused(one_triangle([](nlohmann::json& j) { j["meshes"][0]["primitives"][0]["indices"] = 7; }), "");
  expect_refused(
      one_triangle([](nlohmann::json& j) { j["meshes"][0]["primitives"][0]["attributes"].erase("POSITION"); }),
      kDoesNotFit);
}

TEST(ReadGltf, RefusesSparseAccessors) {
  expect_refused(one_triangle([](nlohmann::json& j) {
                   j["accessors"][0]["sparse"] = {{"count", 1},
                                                  {"indices", {{"bufferView", 1}, {"componentType", 5123}}},
                                                  {"values", {{"bufferView", 0}}}};
                 }),
                 "accessor 0 is sparse, which orchidc compare does not read");
}

TEST(ReadGltf, RefusesANodeThatIsNotThere) {
  expect_refused(one_triangle([](nlohmann::json& j) { j["scenes"][0]["nodes"] = {0, 5}; }), "");
}

TEST(ReadGltf, RefusesACycleOfNodes) {
  Problems problems;
  const auto meshes = read(one_triangle([](nlohmann::json& j) { j["nodes"][0]["children"] = {0}; }), problems);
  EXPECT_FALSE(meshes.has_value());
  ASSERT_EQ(problems.list().size(), 1u);
  EXPECT_EQ(problems.list()[0].kind, ProblemKind::BadInput);
}

TEST(ReadGltf, RefusesAnExternalBufferWithoutAFolder) {
  expect_refused(one_triangle([](nlohmann::json& j) { j["buffers"][0]["uri"] = "triangle.bin"; }), "triangle.bin");
}

TEST(ReadGltf, AppliesNodeTransformsParentFirst) {
  Problems problems;
  const auto meshes = read(one_triangle([](nlohmann::json& j) {
                             j["nodes"][0]["translation"] = {1, 2, 3};
                             j["nodes"][0]["scale"] = {2, 2, 2};
                             j["nodes"].push_back({{"name", "parent"}, {"children", {0}}, {"translation", {10, 0, 0}}});
                             j["scenes"][0]["nodes"] = {1};
                           }),
                           problems);
  ASSERT_TRUE(meshes.has_value());
  ASSERT_EQ(meshes->size(), 1u);  // the parent has no mesh
  const std::vector<Vec3>& p = (*meshes)[0].positions;
  ASSERT_EQ(p.size(), 3u);
  EXPECT_EQ(p[0].x, 11.0);  // (0, 0, 0) scaled, moved by the child, then by the parent
  EXPECT_EQ(p[0].y, 2.0);
  EXPECT_EQ(p[0].z, 3.0);
  EXPECT_EQ(p[1].x, 13.0);  // (1, 0, 0) scaled by 2 first
  EXPECT_EQ(p[2].y, 4.0);
}

TEST(ReadGltf, AppliesARotation) {
  Problems problems;
  // A quarter turn about z: x goes to y.
  const double h = std::sqrt(0.5);
  const auto meshes = read(one_triangle([h](nlohmann::json& j) {
                             j["nodes"][0]["rotation"] = {0, 0, h, h};
                           }),
                           problems);
  ASSERT_TRUE(meshes.has_value());
  const Vec3 p = (*meshes)[0].positions[1];
  EXPECT_NEAR(p.x, 0.0, 1e-12);
  EXPECT_NEAR(p.y, 1.0, 1e-12);
}

TEST(ReadGltf, NamesAMeshByItsNodeElseItsMeshElseItsIndex) {
  Problems problems;
  auto meshes = read(one_triangle([](nlohmann::json& j) { j["nodes"][0].erase("name"); }), problems);
  ASSERT_TRUE(meshes.has_value());
  EXPECT_EQ((*meshes)[0].name, "tri-mesh");
  meshes = read(one_triangle([](nlohmann::json& j) {
                  j["nodes"][0].erase("name");
                  j["meshes"][0].erase("name");
                }),
                problems);
  ASSERT_TRUE(meshes.has_value());
  EXPECT_EQ((*meshes)[0].name, "node 0");
}

TEST(ReadGltf, SkipsPrimitivesThatAreNotTriangles) {
  Problems problems;
  const auto meshes =
      read(one_triangle([](nlohmann::json& j) { j["meshes"][0]["primitives"][0]["mode"] = 1; }), problems);
  ASSERT_TRUE(meshes.has_value());
  ASSERT_EQ(meshes->size(), 1u);
  EXPECT_TRUE((*meshes)[0].positions.empty());
  EXPECT_TRUE((*meshes)[0].triangles.empty());
}

TEST(ReadGltf, WithoutIndicesTakesTheVerticesInThrees) {
  Problems problems;
  const auto meshes =
      read(one_triangle([](nlohmann::json& j) { j["meshes"][0]["primitives"][0].erase("indices"); }), problems);
  ASSERT_TRUE(meshes.has_value());
  EXPECT_EQ((*meshes)[0].triangles, (std::vector<Triangle>{{0, 1, 2}}));
}

// Issue 10: nodes that are not strict trees are malformed, found in one pass, not by a
// counter running out while the same nodes are unrolled again and again.
TEST(ReadGltf, RefusesANodeThatIsItsOwnChild) {
  expect_refused(one_triangle([](nlohmann::json& j) { j["nodes"][0]["children"] = {0}; }),
                 "malformed glTF: node 0 is its own child");
}

TEST(ReadGltf, RefusesANodeWithTwoParents) {
  expect_refused(one_triangle([](nlohmann::json& j) {
                   j["nodes"].push_back({{"children", {0}}});
                   j["nodes"].push_back({{"children", {0}}});
                   j["scenes"][0]["nodes"] = {1, 2};
                 }),
                 "malformed glTF: node 0 has two parents, nodes 1 and 2");
  // A diamond 40 levels deep would be 2^40 paths if it were unrolled.
  expect_refused(one_triangle([](nlohmann::json& j) {
                   for (int i = 1; i <= 40; ++i) j["nodes"].push_back({{"children", {i == 40 ? 0 : i + 1, i == 40 ? 0 : i + 1}}});
                   j["scenes"][0]["nodes"] = {1};
                 }),
                 "has two parents");
}

TEST(ReadGltf, RefusesANodeListedTwiceInAScene) {
  expect_refused(one_triangle([](nlohmann::json& j) { j["scenes"][0]["nodes"] = std::vector<int>(5000, 0); }),
                 "malformed glTF: scene 0 reaches node 0 twice");
}

TEST(ReadGltf, RefusesAChildThatIsNotANode) {
  expect_refused(one_triangle([](nlohmann::json& j) { j["nodes"][0]["children"] = {7}; }), "");
}

TEST(ReadGltf, RefusesASceneRootThatIsAChild) {
  expect_refused(one_triangle([](nlohmann::json& j) {
                   j["nodes"].push_back({{"children", {0}}});
                   j["scenes"][0]["nodes"] = {1, 0};
                 }),
                 "malformed glTF: scene 0 lists node 0, a child of node 1, as a root");
}

TEST(ReadGltf, ANodeMayBeInTwoScenes) {
  Problems problems;
  const auto meshes = read(one_triangle([](nlohmann::json& j) {
                             j.erase("scene");
                             j["scenes"].push_back({{"nodes", {0}}});
                           }),
                           problems);
  ASSERT_TRUE(meshes.has_value()) << problems.list()[0].message;
  EXPECT_EQ(meshes->size(), 2u);  // once per scene, as before
}

// Counts past GltfLimits are refused with the number and the limit, before the memory
// they would take is asked for.
TEST(ReadGltf, RefusesMoreNodesThanTheLimit) {
  const std::string many = one_triangle([](nlohmann::json& j) {
    for (int i = 0; i < 100000; ++i) j["nodes"].push_back({{"mesh", 0}});
  });
  expect_refused(many, "the glTF has more than 65536 nodes, the limit");
  Problems problems;
  GltfLimits limits;
  limits.max_nodes = 2;
  EXPECT_FALSE(read_gltf_meshes_from_memory(one_triangle([](nlohmann::json& j) {
                                              j["nodes"].push_back({{"mesh", 0}});
                                              j["nodes"].push_back({{"mesh", 0}});
                                            }),
                                            "t.gltf", {}, problems, limits));
  ASSERT_EQ(problems.size(), 1u);
  EXPECT_EQ(problems.list()[0].message, "the glTF has more than 2 nodes, the limit");
}

TEST(ReadGltf, RefusesMoreVerticesOrIndicesThanTheLimit) {
  GltfLimits limits;
  limits.max_vertices = 5;  // the one triangle, twice, is 6
  Problems problems;
  const std::string twice = one_triangle([](nlohmann::json& j) {
    j["nodes"].push_back({{"mesh", 0}});
    j["scenes"][0]["nodes"] = {0, 1};
  });
  EXPECT_FALSE(read_gltf_meshes_from_memory(twice, "t.gltf", {}, problems, limits));
  ASSERT_EQ(problems.size(), 1u);
  EXPECT_EQ(problems.list()[0].message, "the glTF has more than 5 vertices, the limit (accessor 0 alone has 3)");
  limits = {};
  limits.max_indices = 3;
  Problems indices;
  EXPECT_FALSE(read_gltf_meshes_from_memory(twice, "t.gltf", {}, indices, limits));
  ASSERT_EQ(indices.size(), 1u);
  EXPECT_NE(indices.list()[0].message.find("more than 3 indices"), std::string::npos);
  limits = {};
  limits.max_primitives = 1;
  Problems primitives;
  EXPECT_FALSE(read_gltf_meshes_from_memory(twice, "t.gltf", {}, primitives, limits));
  ASSERT_EQ(primitives.size(), 1u);
  EXPECT_EQ(primitives.list()[0].message, "the glTF has more than 1 triangle primitives, the limit");
}

TEST(ReadGltf, RefusesAFileOverTheByteLimit) {
  GltfLimits limits;
  limits.max_bytes = 100;
  Problems problems;
  EXPECT_FALSE(read_gltf_meshes_from_memory(one_triangle(), "t.gltf", {}, problems, limits));
  ASSERT_EQ(problems.size(), 1u);
  EXPECT_NE(problems.list()[0].message.find("bytes, more than the limit of 100"), std::string::npos);
}

// tinygltf walks nested JSON recursively: a million-deep array was a SIGSEGV.
TEST(ReadGltf, RefusesJsonNestedTooDeepBeforeTinygltfSeesIt) {
  std::string deep = one_triangle();
  deep.pop_back();
  deep += ", \"extras\": " + std::string(200000, '[') + std::string(200000, ']') + "}";
  expect_refused(deep, "the glTF's JSON nests arrays and objects more than 64 deep, the limit");
}

TEST(ReadGltf, RefusesJsonOfTooManyValues) {
  expect_refused(one_triangle([](nlohmann::json& j) { j["extras"] = std::vector<int>(1 << 21, 0); }),
                 "the glTF's JSON has more than 2097152 values, the limit");
}

// tinygltf 2.7 checks a BIN chunk's length without its 8-byte header, and then copies
// the buffer from up to 8 bytes past the end.
TEST(ReadGltf, RefusesAGlbWhoseBinChunkRunsPastItsEnd) {
  std::string glb = test::written_gltf(two_parts(), GltfContainer::Binary);
  std::uint32_t json_length;
  std::memcpy(&json_length, glb.data() + 12, 4);
  std::uint32_t bin_length;
  std::memcpy(&bin_length, glb.data() + 20 + json_length, 4);
  bin_length += 8;  // claims its own header as data
  std::memcpy(glb.data() + 20 + json_length, &bin_length, 4);
  Problems problems;
  EXPECT_FALSE(read_gltf_meshes_from_memory(glb, "t.glb", {}, problems).has_value());
  ASSERT_EQ(problems.size(), 1u);
  EXPECT_NE(problems.list()[0].message.find("BIN chunk of " + std::to_string(bin_length) + " bytes runs past its end"),
            std::string::npos)
      << problems.list()[0].message;
}

// tests/data/hostile/vertex-far-and-nan.gltf: fuzz_gltf found compare's vertex hash UB
// on such positions; glTF 2.0 section 3.6.2.1 allows no NaN or infinity.
TEST(ReadGltf, RefusesPositionsThatAreNotFinite) {
  for (const float bad : {std::numeric_limits<float>::quiet_NaN(), std::numeric_limits<float>::infinity()}) {
    std::string buffer;
    append(buffer, std::vector<float>{0, 0, 0, 1, bad, 0, 0, 1, 0});
    append(buffer, std::vector<std::uint16_t>{0, 1, 2, 0});
    expect_refused(one_triangle([&](nlohmann::json& j) {
                     j["buffers"][0]["uri"] = "data:application/octet-stream;base64," + base64(buffer);
                   }),
                   "malformed glTF: accessor 0 has a position that is not a finite number");
  }
}

TEST(ReadGltf, CutsAndEscapesWhatTinygltfSays) {
  Problems problems;
  const std::string uri = "data:application/octet-stream;base64,\x1b[31m" + std::string(100000, '!');
  EXPECT_FALSE(read(one_triangle([&](nlohmann::json& j) { j["buffers"][0]["uri"] = uri; }), problems));
  ASSERT_EQ(problems.size(), 1u);
  EXPECT_LT(problems.list()[0].message.size(), 300u);
  EXPECT_EQ(problems.list()[0].message.find('\x1b'), std::string::npos);
}

}  // namespace
}  // namespace orchid

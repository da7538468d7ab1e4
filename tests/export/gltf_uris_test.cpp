// The files a glTF names, read through the one door (issue 10): inside the glTF's folder
// (or an assets folder), regular files only, and every refusal names the uri, not the
// size of a file it should never have opened.
#include "export/gltf_uris.h"

#include <gtest/gtest.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cstdint>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "export/gltf_reader.h"
#include "scratch_dir.h"

namespace orchid {
namespace {

// Three float positions and three unsigned short indices (padded): 44 bytes.
std::string triangle_buffer() {
  const std::vector<float> p{0, 0, 0, 1, 0, 0, 0, 1, 0};
  const std::vector<std::uint16_t> i{0, 1, 2, 0};
  return std::string(reinterpret_cast<const char*>(p.data()), 36) + std::string(reinterpret_cast<const char*>(i.data()), 8);
}

// A glTF of one triangle whose buffer is `buffer_uri`, and with an image at `image_uri`.
std::string gltf_naming(const std::string& buffer_uri, const std::string& image_uri = "") {
  nlohmann::json j = {
      {"asset", {{"version", "2.0"}}},
      {"buffers", {{{"byteLength", 44}, {"uri", buffer_uri}}}},
      {"bufferViews", {{{"buffer", 0}, {"byteLength", 36}}, {{"buffer", 0}, {"byteOffset", 36}, {"byteLength", 6}}}},
      {"accessors",
       {{{"bufferView", 0}, {"componentType", 5126}, {"count", 3}, {"type", "VEC3"}},
        {{"bufferView", 1}, {"componentType", 5123}, {"count", 3}, {"type", "SCALAR"}}}},
      {"meshes", {{{"primitives", {{{"attributes", {{"POSITION", 0}}}, {"indices", 1}}}}}}},
      {"nodes", {{{"name", "tri"}, {"mesh", 0}}}},
      {"scenes", {{{"nodes", {0}}}}},
      {"scene", 0},
  };
  if (!image_uri.empty()) j["images"] = {{{"uri", image_uri}}};
  return j.dump();
}

// A folder holding buf.bin, a symbolic link out of it and a FIFO; the glTF goes in sub/.
class GltfUris : public ::testing::Test {
 protected:
  test::ScratchDir dir{"gltf_uris"};
  test::ScratchDir outside{"gltf_uris_outside"};
  void SetUp() override {
    ::mkdir(dir.file("sub").c_str(), 0700);
    dir.write("sub/buf.bin", triangle_buffer());
    dir.write("sub/a b.bin", triangle_buffer());
    outside.write("secret.bin", triangle_buffer());
    ASSERT_EQ(::symlink(outside.file("secret.bin").c_str(), dir.file("sub/link.bin").c_str()), 0);
    ASSERT_EQ(::mkfifo(dir.file("sub/fifo.bin").c_str(), 0600), 0);
  }
  // The problem reading a glTF that names `uri` (its one problem), or "" if it was read.
  Problem read_naming(const std::string& uri, const std::vector<std::string>& assets = {}) {
    const std::string path = dir.write("sub/m.gltf", gltf_naming(uri));
    Problems problems;
    const auto meshes = read_gltf_meshes(path, problems, assets);
    if (meshes) return {};
    EXPECT_EQ(problems.size(), 1u);
    return problems.list().at(0);
  }
  void expect_refused(const std::string& uri, ProblemKind kind, const std::string& message) {
    SCOPED_TRACE(uri);
    const Problem p = read_naming(uri);
    EXPECT_EQ(p.kind, kind);
    EXPECT_EQ(p.file, dir.file("sub/m.gltf"));
    EXPECT_EQ(p.message, message);
  }
};

TEST_F(GltfUris, ReadsABufferBesideTheGltfAndPercentDecodesItsName) {
  EXPECT_EQ(read_naming("buf.bin").message, "");
  EXPECT_EQ(read_naming("./buf.bin").message, "");
  EXPECT_EQ(read_naming("a%20b.bin").message, "");
}

TEST_F(GltfUris, RefusesNamesThatLeaveTheFolder) {
  expect_refused("../../../../../../../../etc/passwd", ProblemKind::BadInput,
                 "uri '../../../../../../../../etc/passwd' climbs out of its folder with '..'");
  expect_refused("%2e%2e/%2e%2e/etc/passwd", ProblemKind::BadInput, "uri '../../etc/passwd' climbs out of its folder with '..'");
  expect_refused("/etc/passwd", ProblemKind::BadInput,
                 "uri '/etc/passwd' is an absolute path; names inside an input are relative to its folder");
  expect_refused("link.bin", ProblemKind::BadInput, "uri 'link.bin' leads outside the input's folder (through a symbolic link)");
}

TEST_F(GltfUris, AnAssetsFolderWidensWhereNamesMayLead) {
  EXPECT_EQ(read_naming("link.bin", {outside.path()}).message, "");
}

TEST_F(GltfUris, RefusesFoldersFifosAndMissingFiles) {
  expect_refused(".", ProblemKind::BadInput, "uri '.' names a folder, not a file");
  expect_refused("sub/", ProblemKind::BadInput, "uri 'sub/' names a folder, not a file");
  expect_refused("fifo.bin", ProblemKind::CannotOpen, "uri 'fifo.bin': cannot open: not a regular file");  // never blocks
  expect_refused("none.bin", ProblemKind::CannotOpen, "uri 'none.bin': cannot open: No such file or directory");
}

TEST_F(GltfUris, RefusesAnImageOutsideTheFolderThoughImagesAreNotDecoded) {
  const std::string path = dir.write("sub/m.gltf", gltf_naming("buf.bin", "../../../etc/passwd"));
  Problems problems;
  EXPECT_FALSE(read_gltf_meshes(path, problems));
  ASSERT_EQ(problems.size(), 1u);
  EXPECT_EQ(problems.list()[0].message, "uri '../../../etc/passwd' climbs out of its folder with '..'");
}

TEST_F(GltfUris, CountsTheNamedFilesInTheByteLimit) {
  const std::string path = dir.write("sub/m.gltf", gltf_naming("buf.bin"));
  GltfLimits limits;
  limits.max_bytes = test::read_file(path).size() + 43;  // one byte short of the buffer
  Problems problems;
  EXPECT_FALSE(read_gltf_meshes(path, problems, {}, limits));
  ASSERT_EQ(problems.size(), 1u);
  EXPECT_EQ(problems.list()[0].message, "uri 'buf.bin': the file is 44 bytes, more than the limit of 43");
}

TEST_F(GltfUris, WithoutAFolderNothingOutsideTheBytesIsRead) {
  Problems problems;
  EXPECT_FALSE(read_gltf_meshes_from_memory(gltf_naming("buf.bin"), "t.gltf", {}, problems));
  ASSERT_EQ(problems.size(), 1u);
  EXPECT_EQ(problems.list()[0].message, "uri 'buf.bin' names a file outside this input, and none is read here");
}

TEST(GltfUriReader, NeverExpandsANameAndLeavesTheChoiceToTheRead) {
  EXPECT_EQ(gltf_uri_expand("~/$HOME/x", nullptr), "~/$HOME/x");
  EXPECT_TRUE(gltf_uri_exists("/nonexistent", nullptr));
}

}  // namespace
}  // namespace orchid

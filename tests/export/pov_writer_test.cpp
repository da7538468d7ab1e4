#include "export/pov_writer.h"

#include <gtest/gtest.h>

#include "document/read_document.h"

namespace orchid {
namespace {

Flower two_parts() {
  Problems problems;
  auto doc = read_document(SourceFile("f.json", R"({"format": "orchid/1", "name": "pair */ #include \"x\"",
    "components": [
      {"id": "dorsal-sepal", "kind": "sepal", "outline": [[-4, 0], [-1, 0], [-1, 2], [-4, 2]], "material": {"color": "#ff0000"}},
      {"id": "lip", "kind": "labellum", "outline": [[1, 0], [4, 0], [4, 2], [1, 2]]}]})"),
                           problems);
  return *build_flower(*doc, problems);
}

std::size_t count(const std::string& text, const std::string& what) {
  std::size_t n = 0;
  for (std::size_t at = text.find(what); at != std::string::npos; at = text.find(what, at + 1)) ++n;
  return n;
}

TEST(WritePov, IsSelfContainedWithAssumedGammaOne) {
  const std::string scene = write_pov(two_parts(), {});
  EXPECT_EQ(scene.find("#include"), std::string::npos);  // not even from the document's name
  EXPECT_NE(scene.find("assumed_gamma 1.0"), std::string::npos);
  EXPECT_NE(scene.find("#version 3.7;"), std::string::npos);
  EXPECT_EQ(count(scene, "camera {"), 1u);
  EXPECT_GE(count(scene, "light_source {"), 3u);
}

TEST(WritePov, WritesOneMesh2PerPartWithNormalsUvsAndItsColour) {
  const Flower flower = two_parts();
  const std::string scene = write_pov(flower, {});
  EXPECT_EQ(count(scene, "= mesh2 {"), 2u);
  EXPECT_EQ(count(scene, "normal_vectors {"), 2u);
  EXPECT_EQ(count(scene, "uv_vectors {"), 2u);
  EXPECT_NE(scene.find("vertex_vectors { " + std::to_string(flower.parts[0].mesh.positions.size()) + ","),
            std::string::npos);
  EXPECT_NE(scene.find("pigment { color rgb <1,0,0> }"), std::string::npos);
  EXPECT_EQ(count(scene, "double_illuminate"), 2u);
}

TEST(WritePov, MakesIdentifiersFromIdsThatPovRayAccepts) {
  EXPECT_EQ(pov_identifier("dorsal-sepal", 0), "P0_dorsal_sepal");
  const std::string long_id = pov_identifier(std::string(64, 'a'), 123);
  EXPECT_LE(long_id.size(), 40u);  // POV-Ray's limit
  EXPECT_EQ(long_id.substr(0, 5), "P123_");
  const std::string scene = write_pov(two_parts(), {});
  EXPECT_NE(scene.find("#declare P0_dorsal_sepal = mesh2"), std::string::npos);
  EXPECT_NE(scene.find("object { P1_lip }"), std::string::npos);
}

TEST(WritePov, NegatesZForPovRaysLeftHandedAxes) {
  Flower flower = two_parts();
  for (Vec3& p : flower.parts[0].mesh.positions) p.z = 5;  // 5 mm toward the viewer
  const std::string scene = write_pov(flower, {});
  EXPECT_NE(scene.find(",-0.005>"), std::string::npos);
}

TEST(WritePov, FlipsVForPovRaysImageOrigin) {
  Flower flower = two_parts();
  flower.parts[0].mesh.uvs[0] = {0.25, 0.125};
  EXPECT_NE(write_pov(flower, {}).find("<0.25,0.875>"), std::string::npos);
}

TEST(WritePov, GivesTheSameBytesEveryTime) {
  EXPECT_EQ(write_pov(two_parts(), {}), write_pov(two_parts(), {}));
}

TEST(WritePov, UsesAnAreaLightOnlyForFinalQuality) {
  PovOptions draft;
  draft.quality = Quality::Draft;
  EXPECT_EQ(write_pov(two_parts(), draft).find("area_light"), std::string::npos);
  EXPECT_NE(write_pov(two_parts(), {}).find("area_light"), std::string::npos);
  EXPECT_EQ(write_pov(two_parts(), {}).find("jitter"), std::string::npos);  // renders stay deterministic
}

}  // namespace
}  // namespace orchid

#include "flower/flower.h"

#include <gtest/gtest.h>

#include "document/read_document.h"
#include "mesh_checks.h"

namespace orchid {
namespace {

std::optional<Flower> build(const std::string& text, Problems& problems) {
  auto doc = read_document(SourceFile("f.json", text), problems);
  if (!doc) return std::nullopt;
  return build_flower(*doc, problems);
}

const char* kTwoParts = R"({"format": "orchid/1", "head": [0, 0], "components": [
  {"id": "back", "kind": "sepal", "outline": [[5, -3], [25, -3], [25, 3], [5, 3]], "detail": 1},
  {"id": "front", "kind": "petal", "snap": false, "outline": [[5, -3], [25, -3], [25, 3], [5, 3]], "detail": 1}]})";

TEST(BuildFlower, SnapsPartsToTheHeadUnlessToldNot) {
  Problems problems;
  auto flower = build(kTwoParts, problems);
  ASSERT_TRUE(flower);
  double back_min_x = INFINITY, front_min_x = INFINITY;
  for (const Vec3& p : flower->parts[0].mesh.positions) back_min_x = std::min(back_min_x, p.x);
  for (const Vec3& p : flower->parts[1].mesh.positions) front_min_x = std::min(front_min_x, p.x);
  EXPECT_NEAR(back_min_x, 0, 1e-12);   // the edge nearest the head now touches it
  EXPECT_NEAR(front_min_x, 5, 1e-12);  // snap: false
}

TEST(BuildFlower, LaysEachLayerInFrontOfTheOneBehind) {
  Problems problems;
  auto flower = build(kTwoParts, problems);
  ASSERT_TRUE(flower);
  const double z_back = flower->parts[0].mesh.positions[0].z, z_front = flower->parts[1].mesh.positions[0].z;
  EXPECT_LT(z_back, z_front);
  EXPECT_NEAR((z_front - z_back) * metres_per_unit(flower->units), kLayerGapMetres, 1e-12);
}

TEST(BuildFlower, GivesEveryVertexAUnitNormalTowardTheViewerAndAUvInTheUnitSquare) {
  Problems problems;
  auto flower = build(kTwoParts, problems);
  ASSERT_TRUE(flower);
  const Mesh3& m = flower->parts[0].mesh;
  ASSERT_EQ(m.normals.size(), m.positions.size());
  ASSERT_EQ(m.uvs.size(), m.positions.size());
  for (std::size_t i = 0; i < m.positions.size(); ++i) {
    EXPECT_EQ(m.normals[i], (Vec3{0, 0, 1}));
    EXPECT_GE(m.uvs[i].x, 0);
    EXPECT_LE(m.uvs[i].x, 1);
    EXPECT_GE(m.uvs[i].y, 0);
    EXPECT_LE(m.uvs[i].y, 1);
  }
  EXPECT_TRUE(test::is_manifold_disk(flower->parts[0].flat));
}

TEST(BuildFlower, PlacesASelfCrossingOutlineAtTheOffendingPoint) {
  Problems problems;
  EXPECT_FALSE(build(R"({"format": "orchid/1", "components": [
    {"id": "bow", "kind": "cutout",
     "outline": [[0, 0], [4, 4], [4, 0], [0, 4]]}]})",
                     problems));
  ASSERT_EQ(problems.size(), 1u);
  const Problem& p = problems.list()[0];
  EXPECT_EQ(p.component, "bow");
  EXPECT_EQ(p.line, 3u);
  EXPECT_EQ(p.column, 18u);  // point 0
  EXPECT_NE(p.message.find("crosses itself at (2, 2)"), std::string::npos) << p.message;
}

TEST(BuildFlower, RefusesADetailThatWouldMakeAnAbsurdMesh) {
  Problems problems;
  EXPECT_FALSE(build(R"({"format": "orchid/1", "components": [
    {"id": "huge", "kind": "cutout", "detail": 1e-6, "outline": [[0, 0], [40, 0], [40, 40]]}]})",
                     problems));
  ASSERT_EQ(problems.size(), 1u);
  EXPECT_NE(problems.list()[0].message.find("more than the limit"), std::string::npos);
}

TEST(BuildFlower, RefusesAnOutlineTooSmallForGltfFloats) {
  Problems tiny, far;
  EXPECT_FALSE(build(R"({"format": "orchid/1", "components": [
    {"id": "dust", "kind": "cutout", "outline": [[0, 0], [1e-6, 0], [0, 1e-6]]}]})",
                     tiny));
  ASSERT_EQ(tiny.size(), 1u);
  EXPECT_NE(tiny.list()[0].message.find("smaller than a micrometre"), std::string::npos);
  EXPECT_FALSE(build(R"({"format": "orchid/1", "head": [900000, 0], "components": [
    {"id": "speck", "kind": "cutout", "outline": [[0, 0], [0.01, 0], [0, 0.01]]}]})",
                     far));
  ASSERT_EQ(far.size(), 1u);
  EXPECT_NE(far.list()[0].message.find("too small to keep its shape"), std::string::npos);
}

TEST(BuildFlower, RefusesAZeroAreaOutline) {
  Problems problems;
  EXPECT_FALSE(build(R"({"format": "orchid/1", "components": [
    {"id": "flat", "kind": "cutout", "outline": [[0, 0], [1, 1], [2, 2]]}]})",
                     problems));
  ASSERT_EQ(problems.size(), 1u);
  EXPECT_NE(problems.list()[0].message.find("no area"), std::string::npos);
}

}  // namespace
}  // namespace orchid

#include "compare/mesh_compare.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <limits>

namespace orchid {
namespace {

NamedMesh square() {
  return {"sq", {{0, 0, 0}, {1, 0, 0}, {1, 1, 0}, {0, 1, 0}}, {{0, 1, 2}, {0, 2, 3}}};
}

// The same mesh with its vertices listed in another order and its triangles too.
NamedMesh shuffled() {
  // New order: old 2, 0, 3, 1.
  return {"sq", {{1, 1, 0}, {0, 0, 0}, {0, 1, 0}, {1, 0, 0}}, {{0, 2, 1}, {3, 0, 1}}};
}

TEST(CompareMeshes, IgnoresTheOrderOfVerticesTrianglesAndCorners) {
  const auto c = compare_meshes({square()}, {shuffled()}, 1e-9);
  EXPECT_TRUE(c.equal()) << c.differences[0].what;
  EXPECT_EQ(c.vertices, 4u);
}

TEST(CompareMeshes, AcceptsMovesWithinTheTolerance) {
  NamedMesh moved = shuffled();
  moved.positions[0].x += 0.5e-6;
  EXPECT_TRUE(compare_meshes({square()}, {moved}, 1e-6).equal());
  EXPECT_FALSE(compare_meshes({square()}, {moved}, 1e-7).equal());
}

TEST(CompareMeshes, SaysHowManyVerticesMovedAndHowFar) {
  NamedMesh moved = square();
  moved.positions[2] = {1, 1, 0.25};
  const auto c = compare_meshes({square()}, {moved}, 1e-6);
  ASSERT_EQ(c.differences.size(), 1u);
  EXPECT_NE(c.differences[0].what.find("1 of 4 vertices"), std::string::npos) << c.differences[0].what;
  EXPECT_NEAR(c.max_deviation, 0.25, 1e-12);
}

TEST(CompareMeshes, SeesAFlippedTriangle) {
  NamedMesh flipped = square();
  std::swap(flipped.triangles[0][1], flipped.triangles[0][2]);
  EXPECT_FALSE(compare_meshes({square()}, {flipped}, 1e-6).equal());
}

TEST(CompareMeshes, SeesADifferentDiagonal) {
  NamedMesh other = square();
  other.triangles = {{0, 1, 3}, {1, 2, 3}};
  EXPECT_FALSE(compare_meshes({square()}, {other}, 1e-6).equal());
}

TEST(CompareMeshes, MatchesMeshesByName) {
  NamedMesh renamed = square();
  renamed.name = "other";
  const auto c = compare_meshes({square()}, {renamed}, 1e-6);
  ASSERT_EQ(c.differences.size(), 2u);  // "sq" only in A, "other" only in B
}

TEST(CompareMeshes, MatchesCoincidentVerticesOneToOne) {
  // Two vertices at one place (a seam) must find two partners, not share one.
  NamedMesh a{"seam", {{0, 0, 0}, {0, 0, 0}, {1, 0, 0}}, {{0, 2, 1}}};
  NamedMesh b{"seam", {{0, 0, 0}, {1, 0, 0}, {1, 0, 0}}, {{0, 1, 2}}};
  EXPECT_FALSE(compare_meshes({a}, {b}, 1e-6).equal());
}

TEST(CompareMeshes, DoesNotMindWhichOfTwoCoincidentVerticesATriangleUses) {
  // A seam: vertices 1 and 2 stand at one place; B lists them the other way round.
  NamedMesh a{"seam", {{0, 0, 0}, {1, 0, 0}, {1, 0, 0}, {0, 1, 0}, {1, 1, 0}}, {{0, 1, 3}, {2, 4, 3}}};
  NamedMesh b{"seam", {{0, 0, 0}, {1, 0, 0}, {1, 0, 0}, {0, 1, 0}, {1, 1, 0}}, {{0, 2, 3}, {1, 4, 3}}};
  const auto c = compare_meshes({a}, {b}, 1e-6);
  EXPECT_TRUE(c.equal()) << c.differences[0].what;
}

TEST(CompareMeshes, SeesAnExtraMeshOfTheSameName) {
  const auto c = compare_meshes({square()}, {square(), square()}, 1e-6);
  ASSERT_EQ(c.differences.size(), 1u);
  EXPECT_EQ(c.differences[0].what, "only in B");
  EXPECT_FALSE(compare_meshes({square(), square()}, {square()}, 1e-6).equal());
}

}  // namespace
}  // namespace orchid

namespace orchid {
namespace {

// Found by fuzz_gltf (issue 10): a vertex at 1e300, or NaN, in a hostile glTF made the
// cell of the vertex hash an overflowing conversion (UBSan: outside the range of long).
TEST(CompareMeshes, TakesVerticesFarAwayOrNotANumber) {
  const double far = 1e300, nan = std::numeric_limits<double>::quiet_NaN();
  const NamedMesh odd{"odd", {{far, -far, 0}, {nan, 0, 0}, {-far, far, nan}}, {{0, 1, 2}}};
  EXPECT_FALSE(compare_meshes({odd}, {odd}, 1e-6).equal());  // NaN is never within a tolerance
  const NamedMesh far_only{"far", {{far, -far, 0}, {-far, far, 0}, {far, far, far}}, {{0, 1, 2}}};
  EXPECT_TRUE(compare_meshes({far_only}, {far_only}, 1e-6).equal());
}

}  // namespace
}  // namespace orchid

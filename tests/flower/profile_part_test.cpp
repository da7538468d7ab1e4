// A labellum from its profile: a surface with height, which takes no folds.
#include "flower/profile_part.h"

#include <gtest/gtest.h>

#include "documents.h"

namespace orchid {
namespace {

TEST(ProfilePart, CannotBeFolded) {
  const Problem p = test::only(test::kParts, R"({"fold": {"component": "lip", "at": [0, -5], "angle": 20}})");
  EXPECT_NE(p.message.find("is not flat and cannot be folded"), std::string::npos) << p.message;
  EXPECT_EQ(p.component, "lip");
}

TEST(ProfilePart, NeedsAProfileWithHeight) {
  EXPECT_NE(test::only(R"({"format": "orchid/1", "components": [
    {"id": "lip", "kind": "labellum", "profile": [[-4, 0], [0, 0], [4, 0]]}]})")
                .message.find("the profile has no height"),
            std::string::npos);
}

TEST(ProfilePart, SnapsItsProfileToTheHead) {
  Problems problems;
  auto flower = test::with_ops(test::kParts, "", problems);
  ASSERT_TRUE(flower);
  const Part& lip = test::part_named(*flower, "lip");
  EXPECT_EQ(lip.surface, SurfaceKind::Profile);
  double top = -INFINITY;
  for (const Vec3& p : lip.mesh.positions) top = std::max(top, p.y);
  EXPECT_NEAR(top, 2, 1e-9);  // the profile's top, y = -1, moved up onto the head at y = 2
}

}  // namespace
}  // namespace orchid

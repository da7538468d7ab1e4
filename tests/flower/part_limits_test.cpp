// The limits an outline keeps: glTF's float32 reach, and a detail with sane point counts.
#include "flower/part_limits.h"

#include <gtest/gtest.h>

#include "documents.h"

namespace orchid {
namespace {

using test::only;

TEST(PartLimits, RefuseADetailThatWouldMakeAnAbsurdMesh) {
  EXPECT_NE(only(R"({"format": "orchid/1", "components": [
    {"id": "huge", "kind": "cutout", "detail": 1e-6, "outline": [[0, 0], [40, 0], [40, 40]]}]})")
                .message.find("more than the limit"),
            std::string::npos);
}

TEST(PartLimits, RefuseAnOutlineTooSmallForGltfFloats) {
  EXPECT_NE(only(R"({"format": "orchid/1", "components": [
    {"id": "dust", "kind": "cutout", "outline": [[0, 0], [1e-6, 0], [0, 1e-6]]}]})")
                .message.find("smaller than a micrometre"),
            std::string::npos);
  EXPECT_NE(only(R"({"format": "orchid/1", "head": [900000, 0], "components": [
    {"id": "speck", "kind": "cutout", "outline": [[0, 0], [0.01, 0], [0, 0.01]]}]})")
                .message.find("too small to keep its shape"),
            std::string::npos);
}

TEST(PartLimits, CountTheOutlinesPointsAgainstTheLimitAndPlaceTheProblemAtTheDetail) {
  Problems problems;
  auto doc = test::read(R"({"format": "orchid/1", "components": [
    {"id": "q", "kind": "cutout", "detail": 1,
     "outline": [[0, 0], [10, 0], [10, 10], [0, 10]]}]})", problems);
  ASSERT_TRUE(doc);
  const Component& c = doc->components[0];
  BuildLimits limits;
  EXPECT_EQ(limited_spacing(*doc, c, limits, problems), 1.0);  // 40 points: within
  limits.max_outline_points = 39;
  EXPECT_FALSE(limited_spacing(*doc, c, limits, problems));
  ASSERT_EQ(problems.size(), 1u);
  EXPECT_EQ(problems.list()[0].column, 45u);  // at the detail's value
  EXPECT_NE(problems.list()[0].message.find("would put 40 points on the outline, more than the limit of 39"),
            std::string::npos)
      << problems.list()[0].message;
}

}  // namespace
}  // namespace orchid

#include "scene/quality.h"

#include <gtest/gtest.h>

namespace orchid {
namespace {

TEST(ParseQuality, KnowsDraftAndFinal) {
  EXPECT_EQ(parse_quality("draft"), Quality::Draft);
  EXPECT_EQ(parse_quality("final"), Quality::Final);
  EXPECT_FALSE(parse_quality("best"));
  EXPECT_FALSE(parse_quality(""));
}

TEST(ParseQuality, ReadsBackEveryQualityName) {
  for (Quality q : {Quality::Draft, Quality::Final}) EXPECT_EQ(parse_quality(quality_name(q)), q);
}

}  // namespace
}  // namespace orchid

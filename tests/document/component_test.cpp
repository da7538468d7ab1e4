// The component model's small rules: ids, kinds and their default layers.
#include "document/component.h"

#include <gtest/gtest.h>

#include <string>

namespace orchid {
namespace {

TEST(IsComponentId, TakesLettersDigitsDashesAndUnderscores) {
  EXPECT_TRUE(is_component_id("dorsal-sepal"));
  EXPECT_TRUE(is_component_id("petal_2"));
  EXPECT_TRUE(is_component_id("A"));
  EXPECT_TRUE(is_component_id("0"));
  EXPECT_TRUE(is_component_id(std::string(64, 'x')));
}

TEST(IsComponentId, RefusesEmptyLongAndOtherCharacters) {
  EXPECT_FALSE(is_component_id(""));
  EXPECT_FALSE(is_component_id(std::string(65, 'x')));
  for (const char* id : {"a b", "a.b", "a/b", "lip!", "p\u00e9tale", "a\nb", "\"q\""})
    EXPECT_FALSE(is_component_id(id)) << id;
}

TEST(KindName, IsWhatADocumentWrites) {
  EXPECT_STREQ(kind_name(ComponentKind::Sepal), "sepal");
  EXPECT_STREQ(kind_name(ComponentKind::Petal), "petal");
  EXPECT_STREQ(kind_name(ComponentKind::Labellum), "labellum");
  EXPECT_STREQ(kind_name(ComponentKind::Column), "column");
  EXPECT_STREQ(kind_name(ComponentKind::Cutout), "cutout");
}

TEST(DefaultLayer, PutsSepalsBehindPetalsBehindLabellumAndColumn) {
  EXPECT_EQ(default_layer(ComponentKind::Sepal), 0);
  EXPECT_EQ(default_layer(ComponentKind::Petal), 1);
  EXPECT_EQ(default_layer(ComponentKind::Cutout), 1);
  EXPECT_EQ(default_layer(ComponentKind::Labellum), 2);
  EXPECT_EQ(default_layer(ComponentKind::Column), 3);
}

}  // namespace
}  // namespace orchid

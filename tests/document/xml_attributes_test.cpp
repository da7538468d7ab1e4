#include "document/xml_attributes.h"

#include <gtest/gtest.h>

#include <string>

namespace orchid {
namespace {

TEST(XmlAttributes, ReadsBothQuotesWithTheOffsetOfEachValue) {
  const std::string text = R"(<path id='a"b' d = "M 0 0" title='x>y'/>)";
  const auto attributes = scan_start_tag(text, 1);
  ASSERT_EQ(attributes.size(), 3u);
  EXPECT_EQ(attributes[0].name, "id");
  EXPECT_EQ(attributes[0].value, "a\"b");
  EXPECT_EQ(attributes[0].name_offset, 6u);
  EXPECT_EQ(attributes[0].value_offset, 10u);
  EXPECT_EQ(attributes[1].name, "d");
  EXPECT_EQ(attributes[1].value, "M 0 0");
  EXPECT_EQ(text.substr(attributes[1].value_offset, 5), "M 0 0");
  EXPECT_EQ(attributes[2].value, "x>y");  // a '>' in a value does not end the tag
}

TEST(XmlAttributes, StopsAtTheEndOfTheTag) {
  const std::string text = "<g a=\"1\">\n<path d=\"2\"/>";
  const auto attributes = scan_start_tag(text, 1);
  ASSERT_EQ(attributes.size(), 1u);
  EXPECT_EQ(attributes[0].value, "1");
  EXPECT_TRUE(scan_start_tag("<g/>", 1).empty());
  EXPECT_TRUE(scan_start_tag("<g a=\"unclosed", 1).empty());  // never past the text
}

TEST(XmlAttributes, DecodesReferencesAndMapsEachByteBackToTheFile) {
  const std::string text = R"(<p d="M&#32;1&amp;&#x4E2D;&lol;2"/>)";
  const auto attributes = scan_start_tag(text, 1);
  ASSERT_EQ(attributes.size(), 1u);
  const XmlAttribute& d = attributes[0];
  EXPECT_EQ(d.value, "M 1&\xE4\xB8\xAD&lol;2");  // a custom entity is kept as written
  EXPECT_EQ(d.file_offset(0), 6u);                   // M
  EXPECT_EQ(d.file_offset(1), 7u);                   // &#32;
  EXPECT_EQ(d.file_offset(2), 12u);                  // 1
  EXPECT_EQ(d.file_offset(3), 13u);                  // &amp;
  EXPECT_EQ(d.file_offset(4), 18u);                  // the three bytes of &#x4E2D;
  EXPECT_EQ(d.file_offset(6), 18u);
  EXPECT_EQ(d.file_offset(d.value.size() - 1), text.find("2\""));
  EXPECT_EQ(d.file_offset(d.value.size()), text.find("2\"") + 1);  // the closing quote
}

}  // namespace
}  // namespace orchid

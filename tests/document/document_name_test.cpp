// A document's name: characters counted as code points, bad bytes found at their place.
#include "document/document_name.h"

#include <gtest/gtest.h>

#include <string>

#include "document/format_limits.h"

namespace orchid {
namespace {

std::string times(const std::string& s, std::size_t n) {
  std::string out;
  for (std::size_t i = 0; i < n; ++i) out += s;
  return out;
}

TEST(DocumentName, CountsCodePointsNotBytes) {
  EXPECT_EQ(document_name_problem(times("\xc3\xa9", format::kMaxNameChars)), "");          // é, 2 bytes each
  EXPECT_EQ(document_name_problem(times("\xf0\x9f\x8c\xb8", format::kMaxNameChars)), "");  // 4 bytes each
  EXPECT_EQ(document_name_problem(times("\xc3\xa9", format::kMaxNameChars + 1)),
            "\"name\" must be 1 to 128 characters, not 129");
  EXPECT_EQ(document_name_problem(""), "\"name\" must be 1 to 128 characters, not 0");
}

TEST(DocumentName, RefusesBytesThatAreNotUtf8AtTheirPlace) {
  EXPECT_EQ(document_name_problem("orchid\xff"), "\"name\" is not valid UTF-8 (at byte 6)");
  EXPECT_EQ(document_name_problem("\xc3\xa9\xc3"), "\"name\" is not valid UTF-8 (at byte 2)");
  EXPECT_EQ(document_name_problem("\xed\xa0\x80"), "\"name\" is not valid UTF-8 (at byte 0)");  // a surrogate
}

TEST(DocumentName, RefusesControlCharactersAndDel) {
  EXPECT_EQ(document_name_problem("a\x1b[2J"), "\"name\" has a control character (at byte 1)");
  EXPECT_EQ(document_name_problem("a\x7f"), "\"name\" has a control character (at byte 1)");
  EXPECT_EQ(document_name_problem("a b"), "");
}

}  // namespace
}  // namespace orchid

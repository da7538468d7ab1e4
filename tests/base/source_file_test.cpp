// Source files: where a byte offset is (line, and column in UTF-8 characters).
#include "base/source_file.h"

#include <gtest/gtest.h>

#include <string>

namespace orchid {
namespace {

TEST(SourceFile, CountsLinesAndColumnsFromOne) {
  const SourceFile f("f.json", "ab\ncd\n\nef");
  EXPECT_EQ(f.line_column(0).line, 1u);
  EXPECT_EQ(f.line_column(0).column, 1u);
  EXPECT_EQ(f.line_column(1).column, 2u);
  EXPECT_EQ(f.line_column(2).line, 1u);  // the newline belongs to the line it ends
  EXPECT_EQ(f.line_column(2).column, 3u);
  EXPECT_EQ(f.line_column(3).line, 2u);
  EXPECT_EQ(f.line_column(3).column, 1u);
  EXPECT_EQ(f.line_column(6).line, 3u);  // an empty line
  EXPECT_EQ(f.line_column(8).line, 4u);
  EXPECT_EQ(f.line_column(8).column, 2u);
}

TEST(SourceFile, ColumnsCountUtf8Characters) {
  // "é" is two bytes and "𝄞" four; each is one column.
  const std::string text = "{\"n\u00e9\": \"\U0001D11E\", \"x\": 1}";
  const SourceFile f("f.json", text);
  const std::size_t x = text.find("\"x\"");
  ASSERT_NE(x, std::string::npos);
  EXPECT_EQ(x, 16u);                        // bytes before it
  EXPECT_EQ(f.line_column(x).column, 13u);  // characters: {"né": "𝄞", is 12 of them
  EXPECT_EQ(f.line_column(x).line, 1u);
}

TEST(SourceFile, ColumnsRestartAfterAMultiByteLine) {
  const std::string text = "\"\u00e9\u00e9\u00e9\"\n  x";
  const SourceFile f("f.json", text);
  EXPECT_EQ(f.line_column(text.find('x')).line, 2u);
  EXPECT_EQ(f.line_column(text.find('x')).column, 3u);
}

TEST(SourceFile, AByteOrderMarkIsNoColumn) {
  const std::string text = "\xEF\xBB\xBF{}";
  const SourceFile f("f.json", text);
  EXPECT_EQ(f.line_column(3).column, 1u);  // the "{"
  EXPECT_EQ(f.line_column(4).column, 2u);
  EXPECT_EQ(f.line_column(1).column, 1u);  // inside the mark itself
}

TEST(SourceFile, AnOffsetPastTheEndIsTheEnd) {
  const SourceFile f("f.json", "ab\ncd");
  EXPECT_EQ(f.line_column(1000).line, 2u);
  EXPECT_EQ(f.line_column(1000).column, 3u);
  const SourceFile empty("e.json", "");
  EXPECT_EQ(empty.line_column(5).line, 1u);
  EXPECT_EQ(empty.line_column(5).column, 1u);
}

}  // namespace
}  // namespace orchid

// Source files and problems: where a byte offset is (line, and column in UTF-8
// characters), how a problem is printed, and how many are kept.
#include "document/source.h"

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

TEST(FormatProblem, NamesFileLineColumnAndComponent) {
  EXPECT_EQ(format_problem({ProblemKind::BadInput, "f.json", 3, 7, "lip", "too few points"}),
            "f.json:3:7: error: component 'lip': too few points");
}

TEST(FormatProblem, LeavesOutWhatIsUnknown) {
  EXPECT_EQ(format_problem({ProblemKind::CannotOpen, "f.json", 0, 0, "", "cannot open"}), "f.json: error: cannot open");
  EXPECT_EQ(format_problem({ProblemKind::MissingTool, "", 0, 0, "", "POV-Ray is not installed"}),
            "error: POV-Ray is not installed");
  EXPECT_EQ(format_problem({ProblemKind::BadInput, "", 0, 0, "lip", "no outline"}),
            "error: component 'lip': no outline");
}

TEST(MessageNumber, HasThreeSignificantDigits) {
  EXPECT_EQ(message_number(0.25), "0.25");
  EXPECT_EQ(message_number(1e-5), "1e-05");
  EXPECT_EQ(message_number(2e6), "2e+06");
  EXPECT_EQ(message_number(3.14159), "3.14");
  EXPECT_EQ(message_number(1000), "1e+03");
  EXPECT_EQ(message_number(0), "0");
}

TEST(Problems, StartsEmptyAndWorstIsBadInput) {
  const Problems p;
  EXPECT_TRUE(p.empty());
  EXPECT_EQ(p.size(), 0u);
  EXPECT_EQ(p.worst(), ProblemKind::BadInput);
}

TEST(Problems, PlacesAProblemAtAnOffset) {
  const SourceFile f("doc.json", "{\n  \"x\": 1\n}");
  Problems p;
  p.at(f, 4, "lip", "unknown key");
  ASSERT_EQ(p.list().size(), 1u);
  const Problem& q = p.list()[0];
  EXPECT_EQ(q.kind, ProblemKind::BadInput);
  EXPECT_EQ(q.file, "doc.json");
  EXPECT_EQ(q.line, 2u);
  EXPECT_EQ(q.column, 3u);
  EXPECT_EQ(q.component, "lip");
  EXPECT_EQ(q.message, "unknown key");
}

TEST(Problems, KeepsTheFirstHundredAndCountsTheRest) {
  const SourceFile f("doc.json", "{}");
  Problems p;
  for (std::size_t i = 0; i < Problems::kMaxKept + 50; ++i) p.at(f, 0, "", "problem " + std::to_string(i));
  p.add({ProblemKind::BadInput, "doc.json", 1, 1, "", "one more"});
  EXPECT_TRUE(p.full());
  EXPECT_EQ(p.list().size(), Problems::kMaxKept);
  EXPECT_EQ(p.dropped(), 51u);
  EXPECT_EQ(p.size(), Problems::kMaxKept + 51);
  EXPECT_EQ(p.list().front().message, "problem 0");
  EXPECT_EQ(p.list().back().message, "problem 99");
}

TEST(Problems, WorstOutranksBadDataWithFailuresOfFilesAndTools) {
  Problems p;
  p.add({ProblemKind::BadInput, "a", 0, 0, "", "bad"});
  EXPECT_EQ(p.worst(), ProblemKind::BadInput);
  p.add({ProblemKind::CannotCreate, "b", 0, 0, "", "cannot create"});
  EXPECT_EQ(p.worst(), ProblemKind::CannotCreate);
  p.add({ProblemKind::Io, "c", 0, 0, "", "read error"});
  EXPECT_EQ(p.worst(), ProblemKind::Io);
  p.add({ProblemKind::CannotOpen, "d", 0, 0, "", "cannot open"});
  EXPECT_EQ(p.worst(), ProblemKind::CannotOpen);
  p.add({ProblemKind::BadInput, "e", 0, 0, "", "bad again"});
  EXPECT_EQ(p.worst(), ProblemKind::CannotOpen);
  p.add({ProblemKind::MissingTool, "", 0, 0, "", "no POV-Ray"});
  EXPECT_EQ(p.worst(), ProblemKind::MissingTool);
  p.add({ProblemKind::ToolFailed, "", 0, 0, "", "POV-Ray failed"});
  EXPECT_EQ(p.worst(), ProblemKind::ToolFailed);
}

TEST(Problems, WorstCountsProblemsPastTheCap) {
  Problems p;
  for (std::size_t i = 0; i < Problems::kMaxKept; ++i) p.add({ProblemKind::BadInput, "a", 1, 1, "", "bad"});
  p.add({ProblemKind::CannotOpen, "b", 0, 0, "", "cannot open"});
  EXPECT_EQ(p.dropped(), 1u);
  EXPECT_EQ(p.worst(), ProblemKind::CannotOpen);
  // A lesser kind dropped later does not hide the worse one dropped before it.
  p.add({ProblemKind::CannotCreate, "c", 0, 0, "", "cannot create"});
  EXPECT_EQ(p.worst(), ProblemKind::CannotOpen);
}

}  // namespace
}  // namespace orchid

// Problems: how one is printed, where it is placed, how many are kept, which is worst.
#include "base/problems.h"

#include <gtest/gtest.h>

#include <string>

#include "base/quote.h"

namespace orchid {
namespace {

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

TEST(FormatProblem, NeverPrintsARawControlByteOrAnEndlessLine) {
  EXPECT_EQ(format_problem({ProblemKind::BadInput, "f\x1b.json", 1, 2, "a\x07", "bad \xff byte"}),
            "f\\x1b.json:1:2: error: component 'a\\x07': bad \\xff byte");
  const std::string message = format_problem({ProblemKind::BadInput, "f.json", 0, 0, "", std::string(1 << 20, 'k')});
  EXPECT_LT(message.size(), kMessageChars + 100);
}

}  // namespace
}  // namespace orchid

// The command's bytes budget: the sizes of all its inputs, added before any is read.
#include "document/input_budget.h"

#include <gtest/gtest.h>
#include <sys/stat.h>

#include "document/read_document.h"
#include "scratch_dir.h"

namespace orchid {
namespace {

TEST(InputBudget, RefusesAtTheFileThatCrossesTheBudget) {
  test::ScratchDir dir("input-budget");
  const std::string a = dir.write("a.json", std::string(600, ' ')), b = dir.write("b.json", std::string(500, ' '));
  Problems problems;
  EXPECT_TRUE(inputs_within_budget({a, b}, 1100, problems));
  EXPECT_FALSE(inputs_within_budget({a, b}, 1099, problems));
  ASSERT_EQ(problems.size(), 1u);
  EXPECT_EQ(format_problem(problems.list()[0]),
            b + ": error: with this file the inputs of the command come to 1100 bytes, more than the budget of 1099 for "
                "one command");
}

TEST(InputBudget, LeavesWhatIsNotARegularFileToItsReaderWithoutOpeningIt) {
  test::ScratchDir dir("input-budget");
  const std::string fifo = dir.file("fifo");
  ASSERT_EQ(mkfifo(fifo.c_str(), 0600), 0);  // no writer: opening it would block
  Problems problems;
  EXPECT_TRUE(inputs_within_budget({fifo, dir.file("missing.json")}, 0, problems));
  EXPECT_TRUE(problems.empty());
}

TEST(ReadDocument, RefusesADocumentInMemoryOverTheFileLimit) {
  ReadLimits limits;
  limits.max_file_bytes = 10;
  Problems problems;
  EXPECT_FALSE(read_document(SourceFile("m.json", R"({"format": "orchid/1"})"), problems, limits));
  ASSERT_EQ(problems.size(), 1u);
  EXPECT_EQ(format_problem(problems.list()[0]), "m.json: error: the file is 22 bytes, more than the limit of 10");
}

}  // namespace
}  // namespace orchid

#include "document/load_source.h"

#include <gtest/gtest.h>

#include <cstdio>
#include <fstream>

namespace orchid {
namespace {

TEST(LoadSource, ReadsAWholeFile) {
  const std::string path = testing::TempDir() + "load_source_test.json";
  std::ofstream(path, std::ios::binary) << "{\n  \"a\": 1\n}";
  Problems problems;
  const auto source = load_source(path, 1024, problems);
  ASSERT_TRUE(source);
  EXPECT_EQ(source->path(), path);
  EXPECT_EQ(source->text(), "{\n  \"a\": 1\n}");
  EXPECT_TRUE(problems.empty());
  std::remove(path.c_str());
}

TEST(LoadSource, TellsAMissingFileOrADirectoryFromBadData) {
  Problems problems;
  EXPECT_FALSE(load_source("/nonexistent/doc.json", 1024, problems));
  EXPECT_EQ(problems.worst(), ProblemKind::CannotOpen);
  Problems directory;
  EXPECT_FALSE(load_source("/tmp", 1024, directory));
  ASSERT_EQ(directory.size(), 1u);
  EXPECT_EQ(directory.list()[0].message, "cannot open: not a regular file");
}

TEST(LoadSource, RefusesAFileOverTheSizeLimit) {
  Problems problems;
  EXPECT_FALSE(load_source("/proc/self/exe", 16, problems));
  EXPECT_EQ(problems.worst(), ProblemKind::BadInput);
}

}  // namespace
}  // namespace orchid

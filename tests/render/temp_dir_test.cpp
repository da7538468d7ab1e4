#include "render/temp_dir.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

namespace orchid {
namespace {

namespace fs = std::filesystem;

TEST(TempDir, IsAnAbsoluteNewFolderNamedByItsPrefix) {
  const auto dir = TempDir::make("orchidc-test");
  ASSERT_TRUE(dir);
  EXPECT_TRUE(fs::path(dir->path()).is_absolute());
  EXPECT_TRUE(fs::is_directory(dir->path()));
  EXPECT_EQ(fs::path(dir->path()).filename().string().rfind("orchidc-test-", 0), 0u);
  EXPECT_TRUE(fs::is_empty(dir->path()));
}

TEST(TempDir, RemovesItselfAndEverythingInIt) {
  std::string path;
  {
    const auto dir = TempDir::make("orchidc-test");
    ASSERT_TRUE(dir);
    path = dir->path();
    fs::create_directories(path + "/a/b");
    std::ofstream(path + "/a/b/left-over.pov-state") << "x";
  }
  EXPECT_FALSE(fs::exists(path));
}

TEST(TempDir, AMovedFromFolderRemovesNothing) {
  auto first = TempDir::make("orchidc-test");
  ASSERT_TRUE(first);
  const std::string path = first->path();
  {
    TempDir second(std::move(*first));
    EXPECT_EQ(second.path(), path);
    first.reset();  // the moved-from one goes first
    EXPECT_TRUE(fs::exists(path));
  }
  EXPECT_FALSE(fs::exists(path));
}

TEST(TempDir, IsNullWhereNoFolderCanBeMade) {
  const char* old = std::getenv("TMPDIR");
  const std::string saved = old ? old : "";
  ::setenv("TMPDIR", "/nonexistent/orchidc", 1);
  EXPECT_FALSE(TempDir::make("orchidc-test"));
  if (old) ::setenv("TMPDIR", saved.c_str(), 1);
  else ::unsetenv("TMPDIR");
}

}  // namespace
}  // namespace orchid

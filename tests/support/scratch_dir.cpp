#include "scratch_dir.h"

#include <gtest/gtest.h>
#include <stdlib.h>

#include <filesystem>
#include <fstream>
#include <iterator>

namespace orchid::test {

ScratchDir::ScratchDir(const std::string& prefix) {
  std::string pattern = ::testing::TempDir() + prefix + "-XXXXXX";
  if (::mkdtemp(pattern.data())) path_ = pattern;
  EXPECT_FALSE(path_.empty()) << "cannot make a folder " << pattern;
}

ScratchDir::~ScratchDir() {
  std::error_code ec;
  if (!path_.empty()) std::filesystem::remove_all(path_, ec);
}

std::string ScratchDir::write(const std::string& name, const std::string& bytes) const {
  const std::string path = file(name);
  std::ofstream(path, std::ios::binary) << bytes;
  return path;
}

std::string read_file(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

}  // namespace orchid::test

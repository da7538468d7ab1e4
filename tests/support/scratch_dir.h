// A folder of files for one test, removed with everything in it when the test ends.
#pragma once

#include <string>

namespace orchid::test {

class ScratchDir {
 public:
  // A new folder under gtest's temporary folder, named `prefix` and a unique tail.
  explicit ScratchDir(const std::string& prefix);
  ~ScratchDir();
  ScratchDir(const ScratchDir&) = delete;
  ScratchDir& operator=(const ScratchDir&) = delete;

  const std::string& path() const { return path_; }
  // The path of `name` inside the folder (not created).
  std::string file(const std::string& name) const { return path_ + "/" + name; }
  // Writes `bytes` to `name` inside the folder and returns its path.
  std::string write(const std::string& name, const std::string& bytes) const;

 private:
  std::string path_;
};

// The whole of a file; empty if it cannot be read.
std::string read_file(const std::string& path);

}  // namespace orchid::test

// A temporary folder that removes itself, with everything in it, when it goes out of
// scope: where POV-Ray runs, so that nothing it writes is left behind. It is registered
// with base/cleanup.h from its creation to its removal, so a signal removes it too.
#pragma once

#include <optional>
#include <string>

namespace orchid {

class TempDir {
 public:
  // A new folder under $TMPDIR (else /tmp) named PREFIX-XXXXXX, as an absolute path;
  // nullopt, with errno set, if it cannot be made.
  static std::optional<TempDir> make(const std::string& prefix);
  TempDir(TempDir&& other) noexcept;
  TempDir(const TempDir&) = delete;
  TempDir& operator=(const TempDir&) = delete;
  TempDir& operator=(TempDir&&) = delete;
  ~TempDir();
  const std::string& path() const { return path_; }

 private:
  TempDir(std::string path, int slot) : path_(std::move(path)), slot_(slot) {}
  std::string path_;  // empty once moved from
  int slot_ = -1;     // in the cleanup registry
};

}  // namespace orchid

#include "render/temp_dir.h"

#include <cstdlib>
#include <filesystem>

namespace orchid {

std::optional<TempDir> TempDir::make(const std::string& prefix) {
  const char* base = std::getenv("TMPDIR");
  std::string pattern = std::string(base && *base ? base : "/tmp") + "/" + prefix + "-XXXXXX";
  if (!::mkdtemp(pattern.data())) return std::nullopt;
  // Absolute, since a child may run inside it with HOME pointing into it.
  std::error_code ec;
  const std::string absolute = std::filesystem::absolute(pattern, ec).string();
  return TempDir(ec ? pattern : absolute);
}

TempDir::TempDir(TempDir&& other) noexcept : path_(std::move(other.path_)) { other.path_.clear(); }

TempDir::~TempDir() {
  // Everything in it, whatever a child left (POV-Ray's .pov-state file after a timeout).
  std::error_code ec;
  if (!path_.empty()) std::filesystem::remove_all(path_, ec);
}

}  // namespace orchid

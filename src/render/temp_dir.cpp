#include "render/temp_dir.h"

#include <unistd.h>

#include <cerrno>
#include <cstdlib>
#include <filesystem>

#include "base/cleanup.h"

namespace orchid {

std::optional<TempDir> TempDir::make(const std::string& prefix) {
  const char* base = std::getenv("TMPDIR");
  std::string pattern = std::string(base && *base ? base : "/tmp") + "/" + prefix + "-XXXXXX";
  // Made and registered as one step, so no signal can leave it behind.
  const cleanup::SignalBlock block;
  if (!::mkdtemp(pattern.data())) return std::nullopt;
  // Absolute, since a child may run inside it with HOME pointing into it.
  std::error_code ec;
  const std::string absolute = std::filesystem::absolute(pattern, ec).string();
  std::string path = ec ? pattern : absolute;
  const int slot = cleanup::add_folder(path.c_str());
  if (slot < 0) {
    ::rmdir(pattern.c_str());
    errno = ENFILE;  // the registry is full: too many temporaries at once
    return std::nullopt;
  }
  return TempDir(std::move(path), slot);
}

TempDir::TempDir(TempDir&& other) noexcept : path_(std::move(other.path_)), slot_(other.slot_) {
  other.path_.clear();
  other.slot_ = -1;
}

TempDir::~TempDir() {
  if (path_.empty()) return;
  // Everything in it, whatever a child left (POV-Ray's .pov-state file after a timeout).
  const cleanup::SignalBlock block;
  std::error_code ec;
  std::filesystem::remove_all(path_, ec);
  cleanup::forget(slot_);
}

}  // namespace orchid

#include "export/output_file.h"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <cstdio>
#include <cstring>

#include "base/cleanup.h"
#include "base/errno_text.h"

namespace orchid {
namespace {

// Writes all of `bytes` to `fd`; errno says why not.
bool write_all(int fd, const std::string& bytes) {
  std::size_t done = 0;
  while (done < bytes.size()) {
    const ssize_t n = ::write(fd, bytes.data() + done, bytes.size() - done);
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0) {
      if (n == 0) errno = EIO;
      return false;
    }
    done += static_cast<std::size_t>(n);
  }
  return true;
}

}  // namespace

OutputSet::~OutputSet() { discard(); }

void OutputSet::discard() {
  const cleanup::SignalBlock block;  // unlinked and forgotten together
  for (const Staged& s : staged_) {
    ::unlink(s.temp.c_str());
    cleanup::forget(s.slot);
  }
  staged_.clear();
}

bool OutputSet::stage(const std::string& path, const std::string& bytes, Problems& problems) {
  const std::size_t slash = path.find_last_of('/');
  const std::string dir = slash == std::string::npos ? "." : path.substr(0, slash == 0 ? 1 : slash);
  struct stat st {};
  if (::stat(path.c_str(), &st) == 0 && S_ISDIR(st.st_mode)) {
    problems.add({ProblemKind::CannotCreate, path, 0, 0, "", "cannot create: it is a folder"});
    return false;
  }
  Staged s{dir + "/.orchidc-XXXXXX", path, {}, -1, false};
  staged_.reserve(staged_.size() + 1);  // nothing may throw between creating and keeping it
  int fd = -1;
  {
    // Created and registered as one step, so no signal can leave it behind.
    const cleanup::SignalBlock block;
    fd = ::mkstemp(s.temp.data());
    if (fd >= 0 && (s.slot = cleanup::add_file(s.temp.c_str())) < 0) {
      ::close(fd);
      ::unlink(s.temp.c_str());
      problems.add({ProblemKind::CannotCreate, path, 0, 0, "",
                    "cannot create: more than " + std::to_string(cleanup::kSlots) + " files staged at once"});
      return false;
    }
    if (fd >= 0) staged_.push_back(s);
  }
  if (fd < 0) {
    problems.add({ProblemKind::CannotCreate, path, 0, 0, "", "cannot create: " + errno_text(errno)});
    return false;
  }
  // mkstemp makes the file 0600; outputs are ordinary files.
  const mode_t mask = ::umask(0);
  ::umask(mask);
  ::fchmod(fd, 0666 & ~mask);
  if (!write_all(fd, bytes)) {
    problems.add({ProblemKind::Io, path, 0, 0, "", "write error: " + errno_text(errno)});
    ::close(fd);
    return false;  // the temporary goes with discard()
  }
  if (::close(fd) != 0) {
    problems.add({ProblemKind::Io, path, 0, 0, "", "write error: " + errno_text(errno)});
    return false;
  }
  return true;
}

bool OutputSet::commit(Problems& problems) {
  // A signal waits until every output is in place or every target is as it was; the
  // renames take microseconds. Held off, it needs no registry entry for the backups.
  const cleanup::SignalBlock block;
  // Keep the files about to be replaced, so that a failure part way can undo.
  for (Staged& s : staged_) {
    struct stat st {};
    s.existed = ::lstat(s.target.c_str(), &st) == 0;
    const std::string backup = s.temp + ".old";
    if (s.existed && ::link(s.target.c_str(), backup.c_str()) == 0) s.backup = backup;
  }
  auto drop_backups = [this] {
    for (const Staged& s : staged_)
      if (!s.backup.empty()) ::unlink(s.backup.c_str());
  };
  for (std::size_t i = 0; i < staged_.size(); ++i) {
    if (::rename(staged_[i].temp.c_str(), staged_[i].target.c_str()) == 0) continue;
    problems.add({ProblemKind::Io, staged_[i].target, 0, 0, "", "cannot rename into place: " + errno_text(errno)});
    for (std::size_t j = 0; j < i; ++j) {  // undo the ones already renamed
      if (!staged_[j].backup.empty()) {
        ::rename(staged_[j].backup.c_str(), staged_[j].target.c_str());
        staged_[j].backup.clear();
      } else if (!staged_[j].existed) {
        ::unlink(staged_[j].target.c_str());  // it did not exist before
      }  // else it could not be kept (no hard links here): the new one stays, nothing is lost twice
      cleanup::forget(staged_[j].slot);
    }
    drop_backups();
    staged_.erase(staged_.begin(), staged_.begin() + static_cast<std::ptrdiff_t>(i));
    discard();
    return false;
  }
  drop_backups();
  for (const Staged& s : staged_) cleanup::forget(s.slot);
  staged_.clear();
  return true;
}

}  // namespace orchid

#include "export/output_file.h"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <cstdio>
#include <cstring>

namespace orchid {

OutputSet::~OutputSet() { discard(); }

void OutputSet::discard() {
  for (const Staged& s : staged_) ::unlink(s.temp.c_str());
  staged_.clear();
}

bool OutputSet::stage(const std::string& path, const std::string& bytes, Problems& problems) {
  const std::size_t slash = path.find_last_of('/');
  const std::string dir = slash == std::string::npos ? "." : path.substr(0, slash == 0 ? 1 : slash);
  const std::string base = slash == std::string::npos ? path : path.substr(slash + 1);
  struct stat st {};
  if (::stat(path.c_str(), &st) == 0 && S_ISDIR(st.st_mode)) {
    problems.add({ProblemKind::CannotCreate, path, 0, 0, "", "cannot create: it is a folder"});
    return false;
  }
  std::string temp = dir + "/." + base + ".tmp-XXXXXX";
  const int fd = ::mkstemp(temp.data());
  if (fd < 0) {
    problems.add({ProblemKind::CannotCreate, path, 0, 0, "", std::string("cannot create: ") + std::strerror(errno)});
    return false;
  }
  // mkstemp makes the file 0600; outputs are ordinary files.
  const mode_t mask = ::umask(0);
  ::umask(mask);
  ::fchmod(fd, 0666 & ~mask);
  staged_.push_back({temp, path, {}});
  std::size_t done = 0;
  while (done < bytes.size()) {
    const ssize_t n = ::write(fd, bytes.data() + done, bytes.size() - done);
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0) {
      problems.add({ProblemKind::Io, path, 0, 0, "", std::string("write error: ") + std::strerror(errno)});
      ::close(fd);
      return false;
    }
    done += static_cast<std::size_t>(n);
  }
  if (::close(fd) != 0) {
    problems.add({ProblemKind::Io, path, 0, 0, "", std::string("write error: ") + std::strerror(errno)});
    return false;
  }
  return true;
}

bool OutputSet::commit(Problems& problems) {
  // Keep the files about to be replaced, so that a failure part way can undo.
  for (Staged& s : staged_) {
    const std::string backup = s.temp + ".old";
    if (::link(s.target.c_str(), backup.c_str()) == 0) s.backup = backup;
  }
  auto drop_backups = [this] {
    for (const Staged& s : staged_)
      if (!s.backup.empty()) ::unlink(s.backup.c_str());
  };
  for (std::size_t i = 0; i < staged_.size(); ++i) {
    if (::rename(staged_[i].temp.c_str(), staged_[i].target.c_str()) == 0) continue;
    problems.add({ProblemKind::Io, staged_[i].target, 0, 0, "",
                  std::string("cannot rename into place: ") + std::strerror(errno)});
    for (std::size_t j = 0; j < i; ++j) {  // undo the ones already renamed
      if (staged_[j].backup.empty()) {
        ::unlink(staged_[j].target.c_str());  // it did not exist before
      } else {
        ::rename(staged_[j].backup.c_str(), staged_[j].target.c_str());
        staged_[j].backup.clear();
      }
    }
    drop_backups();
    staged_.erase(staged_.begin(), staged_.begin() + static_cast<std::ptrdiff_t>(i));
    discard();
    return false;
  }
  drop_backups();
  staged_.clear();
  return true;
}

}  // namespace orchid

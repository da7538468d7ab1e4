// The one door for reading input files: regular files only, opened without blocking,
// size-checked first; names found inside an input resolved inside its folder.
#include "base/input_file.h"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <climits>
#include <cstdlib>
#include <cstring>
#include <utility>

#include "base/quote.h"

namespace orchid {
namespace {

struct Fd {
  int fd;
  ~Fd() {
    if (fd >= 0) ::close(fd);
  }
};

std::string too_big(unsigned long long size, std::size_t limit) {
  return "the file is " + std::to_string(size) + " bytes, more than the limit of " + std::to_string(limit);
}

// Reads to the end, at most `max_bytes` + 1 bytes (a file that grows while it is read,
// or a /proc file whose size says 0, is still bounded). False on a read error.
bool read_all(int fd, std::size_t reserve, std::size_t max_bytes, std::string& out) {
  out.reserve(reserve);
  char chunk[65536];
  while (out.size() <= max_bytes) {
    const ssize_t n = ::read(fd, chunk, sizeof chunk);
    if (n < 0 && errno == EINTR) continue;
    if (n < 0) return false;
    if (n == 0) break;
    out.append(chunk, static_cast<std::size_t>(n));
  }
  return true;
}

// The real path of `path`, or "" when it has none (missing, a loop, too long).
std::string real_path(const std::string& path) {
  char buf[PATH_MAX];
  return ::realpath(path.c_str(), buf) ? std::string(buf) : std::string();
}

bool is_inside(const std::string& real, const std::string& folder) {
  const std::string root = real_path(folder);
  if (root.empty()) return false;
  if (root == "/") return true;
  return real.size() > root.size() && real.compare(0, root.size(), root) == 0 && real[root.size()] == '/';
}

// Why `name` may not be followed, from its spelling alone; "" when it may.
std::string spelling_refusal(const std::string& name) {
  if (name.empty()) return "is empty";
  for (const char c : name)
    if (static_cast<unsigned char>(c) < 0x20 || c == 0x7f) return "contains a control character";
  if (name[0] == '/') return "is an absolute path; names inside an input are relative to its folder";
  bool file_seen = false;  // a component that is neither "" nor "."
  std::size_t start = 0;
  while (start <= name.size()) {
    std::size_t end = name.find('/', start);
    if (end == std::string::npos) end = name.size();
    const std::string part = name.substr(start, end - start);
    if (part == "..") return "climbs out of its folder with '..'";
    file_seen = file_seen || (!part.empty() && part != ".");
    start = end + 1;
  }
  const std::size_t last = name.find_last_of('/');
  const std::string tail = last == std::string::npos ? name : name.substr(last + 1);
  if (!file_seen || tail.empty() || tail == ".") return "names a folder, not a file";
  return "";
}

int hex_digit(char c) {
  if (c >= '0' && c <= '9') return c - '0';
  if (c >= 'a' && c <= 'f') return c - 'a' + 10;
  if (c >= 'A' && c <= 'F') return c - 'A' + 10;
  return -1;
}

}  // namespace

std::optional<std::string> read_input_file(const std::string& path, std::size_t max_bytes, Problems& problems) {
  auto fail = [&](ProblemKind kind, std::string message) -> std::optional<std::string> {
    problems.add({kind, path, 0, 0, "", std::move(message)});
    return std::nullopt;
  };
  // A look before opening, so that a device is never opened at all; the fstat below is
  // the check that counts (the name could change in between).
  struct stat st {};
  if (::stat(path.c_str(), &st) != 0) return fail(ProblemKind::CannotOpen, std::string("cannot open: ") + std::strerror(errno));
  if (!S_ISREG(st.st_mode)) return fail(ProblemKind::CannotOpen, "cannot open: not a regular file");
  // O_NONBLOCK: a FIFO put in the file's place opens at once instead of waiting for a writer.
  const Fd f{::open(path.c_str(), O_RDONLY | O_NONBLOCK | O_CLOEXEC | O_NOCTTY)};
  if (f.fd < 0) return fail(ProblemKind::CannotOpen, std::string("cannot open: ") + std::strerror(errno));
  if (::fstat(f.fd, &st) != 0 || !S_ISREG(st.st_mode)) return fail(ProblemKind::CannotOpen, "cannot open: not a regular file");
  if (static_cast<unsigned long long>(st.st_size) > max_bytes)
    return fail(ProblemKind::BadInput, too_big(static_cast<unsigned long long>(st.st_size), max_bytes));
  const int flags = ::fcntl(f.fd, F_GETFL);
  if (flags < 0 || ::fcntl(f.fd, F_SETFL, flags & ~O_NONBLOCK) != 0)
    return fail(ProblemKind::Io, std::string("read error: ") + std::strerror(errno));
  std::string text;
  if (!read_all(f.fd, static_cast<std::size_t>(st.st_size), max_bytes, text))
    return fail(ProblemKind::Io, std::string("read error: ") + std::strerror(errno));
  if (text.size() > max_bytes) return fail(ProblemKind::BadInput, too_big(text.size(), max_bytes));
  return text;
}

InputFolders folders_of(const std::string& path, std::vector<std::string> assets) {
  const std::size_t slash = path.find_last_of('/');
  std::string own = slash == std::string::npos ? "." : slash == 0 ? "/" : path.substr(0, slash);
  return {std::move(own), std::move(assets)};
}

InnerPath resolve_inner_name(const std::string& name, const InputFolders& folders) {
  InnerPath out;
  out.refusal = spelling_refusal(name);
  if (!out.refusal.empty()) return out;
  if (folders.own.empty()) {
    out.refusal = "names a file outside this input, and none is read here";
    return out;
  }
  const std::string real = real_path(folders.own + "/" + name);
  if (real.empty()) {
    out.kind = ProblemKind::CannotOpen;
    out.refusal = std::string("cannot open: ") + std::strerror(errno);
    return out;
  }
  bool inside = is_inside(real, folders.own);
  for (const std::string& assets : folders.assets) inside = inside || is_inside(real, assets);
  if (!inside) {
    out.refusal = "leads outside the input's folder (through a symbolic link)";
    return out;
  }
  struct stat st {};
  if (::stat(real.c_str(), &st) == 0 && S_ISDIR(st.st_mode)) {
    out.refusal = "names a folder, not a file";
    return out;
  }
  out.path = real;
  return out;
}

std::optional<std::string> read_inner_file(const std::string& name, const std::string& what,
                                           const InputFolders& folders, std::size_t max_bytes,
                                           const std::string& input, Problems& problems) {
  const std::string quoted = what + " " + quoted_input(name);
  const InnerPath inner = resolve_inner_name(name, folders);
  if (!inner.refusal.empty()) {
    const char* join = inner.kind == ProblemKind::CannotOpen ? ": " : " ";  // "uri 'a': cannot open: ..."
    problems.add({inner.kind, input, 0, 0, "", quoted + join + inner.refusal});
    return std::nullopt;
  }
  Problems found;  // named after the input, which is where the name is
  std::optional<std::string> bytes = read_input_file(inner.path, max_bytes, found);
  for (const Problem& p : found.list()) problems.add({p.kind, input, 0, 0, "", quoted + ": " + p.message});
  return bytes;
}

std::optional<std::string> percent_decode(const std::string& uri) {
  std::string out;
  out.reserve(uri.size());
  for (std::size_t i = 0; i < uri.size(); ++i) {
    if (uri[i] != '%') {
      out += uri[i];
      continue;
    }
    if (i + 2 >= uri.size()) return std::nullopt;
    const int hi = hex_digit(uri[i + 1]), lo = hex_digit(uri[i + 2]);
    if (hi < 0 || lo < 0) return std::nullopt;
    out += static_cast<char>(hi * 16 + lo);
    i += 2;
  }
  return out;
}

}  // namespace orchid

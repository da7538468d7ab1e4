// Loading an input file: a regular file within the size limit, read in one go.
#include "document/load_source.h"

#include <sys/stat.h>

#include <cerrno>
#include <cstdio>
#include <cstring>

namespace orchid {

std::optional<SourceFile> load_source(const std::string& path, std::size_t max_bytes, Problems& problems) {
  auto problem = [&](ProblemKind kind, std::string message) {
    problems.add({kind, path, 0, 0, "", std::move(message)});
    return std::nullopt;
  };
  std::FILE* f = std::fopen(path.c_str(), "rb");
  if (!f) return problem(ProblemKind::CannotOpen, std::string("cannot open: ") + std::strerror(errno));
  struct stat st {};
  if (fstat(fileno(f), &st) != 0 || !S_ISREG(st.st_mode)) {
    std::fclose(f);
    return problem(ProblemKind::CannotOpen, "cannot open: not a regular file");
  }
  if (static_cast<std::size_t>(st.st_size) > max_bytes) {
    std::fclose(f);
    return problem(ProblemKind::BadInput, "the file is " + std::to_string(st.st_size) +
                                              " bytes, more than the limit of " + std::to_string(max_bytes));
  }
  std::string text(static_cast<std::size_t>(st.st_size), '\0');
  const std::size_t got = std::fread(text.data(), 1, text.size(), f);
  const bool failed = std::ferror(f) != 0 || got != text.size();
  std::fclose(f);
  if (failed) return problem(ProblemKind::Io, "read error");
  return SourceFile(path, std::move(text));
}

}  // namespace orchid

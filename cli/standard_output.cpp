#include "standard_output.h"

#include <cerrno>
#include <cstdio>
#include <iostream>
#include <string>

#include "base/errno_text.h"
#include "exit_codes.h"

namespace orchid::cli {
namespace {

bool failed(const char* command, int err) {
  const std::string prefix = command && *command ? std::string("orchidc ") + command : "orchidc";
  std::fprintf(stderr, "%s: error: cannot write to standard output%s%s\n", prefix.c_str(), err ? ": " : "",
               err ? errno_text(err).c_str() : "");
  return false;
}

}  // namespace

bool write_standard_output(const char* command, const char* bytes, std::size_t n) {
  errno = 0;
  if (std::fwrite(bytes, 1, n, stdout) != n || std::fflush(stdout) != 0) return failed(command, errno);
  return true;
}

int finish_standard_output(const char* command) {
  errno = 0;
  std::cout.flush();
  const bool bad = std::fflush(stdout) != 0 || std::ferror(stdout) || !std::cout;
  const int err = errno;
  if (!bad) return kOk;
  std::clearerr(stdout);  // said once: the exit's own flush must not fail again unseen
  failed(command, err);
  return kIoError;
}

}  // namespace orchid::cli

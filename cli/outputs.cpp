#include "outputs.h"

#include <cstdio>

#include "report.h"

namespace orchid::cli {

bool ends_with(const std::string& s, const char* suffix) {
  const std::size_t n = std::char_traits<char>::length(suffix);
  return s.size() >= n && s.compare(s.size() - n, n, suffix) == 0;
}

int finish_outputs(OutputSet& files, const std::string& to_stdout, Problems& problems, const char* command) {
  if (!files.commit(problems)) return report(problems);
  if (!to_stdout.empty() &&
      (std::fwrite(to_stdout.data(), 1, to_stdout.size(), stdout) != to_stdout.size() || std::fflush(stdout) != 0)) {
    std::fprintf(stderr, "orchidc %s: error: cannot write to standard output\n", command);
    return kIoError;
  }
  return kOk;
}

}  // namespace orchid::cli

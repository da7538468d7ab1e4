#include "outputs.h"

#include <cstdio>

#include "report.h"
#include "standard_output.h"

namespace orchid::cli {

bool ends_with(const std::string& s, const char* suffix) {
  const std::size_t n = std::char_traits<char>::length(suffix);
  return s.size() >= n && s.compare(s.size() - n, n, suffix) == 0;
}

int finish_outputs(OutputSet& files, const std::string& to_stdout, Problems& problems, const char* command) {
  if (!files.commit(problems)) return report(problems);
  if (!to_stdout.empty() && !write_standard_output(command, to_stdout.data(), to_stdout.size())) return kIoError;
  return kOk;
}

}  // namespace orchid::cli

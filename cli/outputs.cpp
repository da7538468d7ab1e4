#include "outputs.h"

#include <cctype>
#include <cstdio>

#include "report.h"
#include "standard_output.h"

namespace orchid::cli {

bool has_extension(const std::string& path, const char* extension) {
  const std::size_t n = std::char_traits<char>::length(extension);
  if (path.size() < n) return false;
  for (std::size_t i = 0; i < n; ++i) {
    const unsigned char c = static_cast<unsigned char>(path[path.size() - n + i]);
    if (std::tolower(c) != std::tolower(static_cast<unsigned char>(extension[i]))) return false;
  }
  return true;
}

int finish_outputs(OutputSet& files, const std::string& to_stdout, Problems& problems, const char* command) {
  if (!files.commit(problems)) return report(problems);
  if (!to_stdout.empty() && !write_standard_output(command, to_stdout.data(), to_stdout.size())) return kIoError;
  return kOk;
}

}  // namespace orchid::cli

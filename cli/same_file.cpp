#include "same_file.h"

#include <sys/stat.h>

#include <cstdio>

#include "base/quote.h"
#include "exit_codes.h"

namespace orchid::cli {

int refuse_outputs_over_inputs(const char* command, const std::vector<std::string>& inputs,
                               const std::vector<std::string>& outputs) {
  for (const std::string& out : outputs) {
    struct stat o {};
    if (out == "-" || out.empty() || ::stat(out.c_str(), &o) != 0) continue;  // stat follows a symlink
    for (const std::string& in : inputs) {
      struct stat i {};
      if (::stat(in.c_str(), &i) != 0 || i.st_dev != o.st_dev || i.st_ino != o.st_ino) continue;
      std::fprintf(stderr, "orchidc %s: error: the output %s is the input %s (the same file); writing it would "
                           "destroy the input, so nothing was written: name another output\n",
                   command, quoted_input(out, '\'', kQuotedPathChars).c_str(),
                   quoted_input(in, '\'', kQuotedPathChars).c_str());
      return kUsage;
    }
  }
  return kOk;
}

}  // namespace orchid::cli

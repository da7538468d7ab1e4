// orchidc schema: print the JSON Schema of the document formats.
#include <cstdio>

#include "commands.h"
#include "document/schema.h"
#include "exit_codes.h"

namespace orchid::cli {

int run_schema() {
  const auto text = orchid::json_schema();
  return std::fwrite(text.data(), 1, text.size(), stdout) == text.size() && std::fflush(stdout) == 0 ? kOk : kIoError;
}

}  // namespace orchid::cli

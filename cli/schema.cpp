// orchidc schema: print the JSON Schema of the document formats.
#include <cstdio>

#include "commands.h"
#include "document/schema.h"
#include "exit_codes.h"
#include "standard_output.h"

namespace orchid::cli {

int run_schema() {
  const auto text = orchid::json_schema();
  return write_standard_output("schema", text.data(), text.size()) ? kOk : kIoError;
}

}  // namespace orchid::cli

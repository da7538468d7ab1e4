// orchidc schema: print the JSON Schema of the document formats.
#include <cstdio>

#include "commands.h"
#include "document/schema.h"
#include "exit_codes.h"

namespace orchid::cli {

void add_schema(CLI::App& app, int& exit_code) {
  CLI::App* cmd = app.add_subcommand(
      "schema",
      "Print the JSON Schema (draft 2020-12) of orchid documents (\"orchid/1\") and operations\n"
      "files (\"orchid-ops/1\"), for editors and for validating documents in your own CI.");
  cmd->callback([&exit_code] {
    const auto text = orchid::json_schema();
    exit_code = std::fwrite(text.data(), 1, text.size(), stdout) == text.size() && std::fflush(stdout) == 0 ? kOk : kIoError;
  });
}

}  // namespace orchid::cli

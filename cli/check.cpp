// orchidc check DOC: validate only; every problem is printed, nothing is written.
#include <cstdio>

#include "commands.h"
#include "exit_codes.h"
#include "load.h"

namespace orchid::cli {

void add_check(CLI::App& app, int& exit_code) {
  auto path = std::make_shared<std::string>();
  auto ops = std::make_shared<std::vector<std::string>>();
  CLI::App* cmd = app.add_subcommand(
      "check",
      "Validate DOC without writing anything: the format, every stroke, and whether each\n"
      "outline can be a sheet of paper (it is preprocessed and triangulated, as build would).\n"
      "Prints 'DOC: ok' and exits 0, or prints each problem as FILE:LINE:COL: error: ... and exits 65.");
  cmd->add_option("DOC", *path, "the orchid document (JSON, format \"orchid/1\")")->required();
  add_ops_option(cmd, *ops);
  cmd->callback([path, ops, &exit_code] {
    Problems problems;
    auto flower = load_flower(*path, *ops, problems);
    exit_code = report(problems);
    if (exit_code == kOk)
      std::printf("%s: ok (%zu component%s)\n", path->c_str(), flower->parts.size(), flower->parts.size() == 1 ? "" : "s");
  });
}

}  // namespace orchid::cli

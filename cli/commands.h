// One function per subcommand: each adds itself to the app and sets `exit_code` when run.
#pragma once

#include <CLI/CLI.hpp>

namespace orchid::cli {

void add_build(CLI::App& app, int& exit_code);
void add_check(CLI::App& app, int& exit_code);
void add_schema(CLI::App& app, int& exit_code);
void add_render(CLI::App& app, int& exit_code);
void add_compare(CLI::App& app, int& exit_code);
void add_analyze(CLI::App& app, int& exit_code);

}  // namespace orchid::cli

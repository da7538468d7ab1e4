// One function per subcommand, each taking its arguments as a plain value and returning
// the exit code (cli/exit_codes.h). The command line that fills those values, with every
// option and help text, is cli/main.cpp: the only file that includes CLI11.
#pragma once

#include <string>
#include <vector>

namespace orchid::cli {

struct BuildArgs {
  std::string document;
  std::vector<std::string> ops, outputs;
};
int run_build(const BuildArgs& args);

struct CheckArgs {
  std::string document;
  std::vector<std::string> ops;
};
int run_check(const CheckArgs& args);

struct RenderArgs {
  std::string document, output, scene;
  std::vector<std::string> ops;
  std::string view = "three-quarter", size = "800x600", quality = "final";
  double timeout = 600;
};
int run_render(const RenderArgs& args);

struct AnalyzeArgs {
  std::string document;
  std::vector<std::string> ops, outputs;
};
int run_analyze(const AnalyzeArgs& args);

struct CompareArgs {
  std::string a, b, diff;
  double tolerance = 1e-6;  // metres
  double threshold = 0.1;   // per channel, 0..1
  double percent = 0.2;     // of the pixels
};
int run_compare(const CompareArgs& args);

struct ConvertArgs {
  std::string input, output;
  std::vector<std::string> ops;
};
int run_convert(const ConvertArgs& args);

int run_schema();

}  // namespace orchid::cli

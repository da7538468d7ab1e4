// orchidc analyze DOC -o OUT.json|OUT.svg: the fold analysis, as data or as a picture.
#include <cstdio>
#include <string>
#include <vector>

#include "base/quote.h"
#include "commands.h"
#include "export/analysis_writer.h"
#include "export/output_file.h"
#include "load_flower.h"
#include "outputs.h"
#include "report.h"
#include "same_file.h"

namespace orchid::cli {
int run_analyze(const AnalyzeArgs& args) {
  for (const std::string& out : args.outputs)
    if (!has_extension(out, ".json") && !has_extension(out, ".svg") && out != "-") {
      std::fprintf(stderr, "orchidc analyze: error: write .json, .svg, or - for JSON on standard output, not %s\n",
                   quoted_input(out, '\'', kQuotedPathChars).c_str());
      return kUsage;
    }
  std::vector<std::string> inputs = args.ops;
  inputs.push_back(args.document);
  if (const int refused = refuse_outputs_over_inputs("analyze", inputs, args.outputs)) return refused;
  Problems problems;
  auto flower = load_flower(args.document, args.ops, problems, true);
  if (!flower) return report(problems);
  OutputSet files;
  std::string to_stdout;
  for (const std::string& out : args.outputs) {
    const std::string bytes = has_extension(out, ".svg") ? write_analysis_svg(*flower) : write_analysis_json(*flower);
    if (out == "-") to_stdout = bytes;
    else if (!files.stage(out, bytes, problems)) return report(problems);
  }
  return finish_outputs(files, to_stdout, problems, "analyze");
}

}  // namespace orchid::cli

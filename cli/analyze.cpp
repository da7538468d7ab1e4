// orchidc analyze DOC -o OUT.json|OUT.svg: the fold analysis, as data or as a picture.
#include <cstdio>
#include <string>
#include <vector>

#include "commands.h"
#include "exit_codes.h"
#include "export/analysis_writer.h"
#include "export/output_file.h"
#include "load.h"

namespace orchid::cli {
namespace {

struct AnalyzeArgs {
  std::vector<std::string> ops;
  std::string document;
  std::vector<std::string> outputs;
};

int run_analyze(const AnalyzeArgs& args) {
  for (const std::string& out : args.outputs)
    if (!ends_with(out, ".json") && !ends_with(out, ".svg") && out != "-") {
      std::fprintf(stderr, "orchidc analyze: error: write .json, .svg, or - for JSON on standard output, not '%s'\n",
                   out.c_str());
      return kUsage;
    }
  Problems problems;
  auto flower = load_flower(args.document, args.ops, problems, true);
  if (!flower) return report(problems);
  OutputSet files;
  std::string to_stdout;
  for (const std::string& out : args.outputs) {
    const std::string bytes = ends_with(out, ".svg") ? write_analysis_svg(*flower) : write_analysis_json(*flower);
    if (out == "-") to_stdout = bytes;
    else if (!files.stage(out, bytes, problems)) return report(problems);
  }
  return finish_outputs(files, to_stdout, problems, "analyze");
}

}  // namespace

void add_analyze(CLI::App& app, int& exit_code) {
  auto args = std::make_shared<AnalyzeArgs>();
  CLI::App* cmd = app.add_subcommand(
      "analyze",
      "The fold analysis of every cutout in DOC (sculpture paper, sections 5 and 6.2): triangles\n"
      "classed terminal, sleeve or junction on the boundary-only triangulation, small branches\n"
      "pruned, fold axes and the foldable areas on either side of each.\n"
      "  .json  format \"orchid-analysis/1\", document units, canvas coordinates\n"
      "  .svg   a picture: triangles coloured by class (pruned ones faded), axes numbered,\n"
      "         foldable areas outlined\n\n"
      "Example:\n  orchidc analyze samples/cutouts/mitten.json -o mitten.svg -o mitten.json");
  cmd->add_option("DOC", args->document, "the orchid document (JSON, format \"orchid/1\")")->required();
  cmd->add_option("-o,--output", args->outputs, "an output file; repeat for both")->required();
  add_ops_option(cmd, args->ops);
  cmd->callback([args, &exit_code] { exit_code = run_analyze(*args); });
}

}  // namespace orchid::cli

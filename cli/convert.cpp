// orchidc convert IN -o OUT: an orchid document from one form to the other (DESIGN.md
// sections 3 and 4), JSON or SVG in (read_document_file tells them apart), the format
// of OUT by its extension, --ops files' operations appended to the document's.
#include <cstdio>
#include <string>
#include <vector>

#include "base/budget.h"
#include "base/quote.h"
#include "commands.h"
#include "convert/write_json.h"
#include "convert/write_svg.h"
#include "document/input_budget.h"
#include "document/read_document.h"
#include "export/output_file.h"
#include "outputs.h"
#include "report.h"
#include "same_file.h"

namespace orchid::cli {

int run_convert(const ConvertArgs& args) {
  const bool svg = has_extension(args.output, ".svg");
  if (!svg && !has_extension(args.output, ".json")) {
    std::fprintf(stderr,
                 "orchidc convert: error: write .json (an orchid/1 document) or .svg (an Inkscape drawing), not %s\n",
                 quoted_input(args.output, '\'', kQuotedPathChars).c_str());
    return kUsage;
  }
  std::vector<std::string> inputs = {args.input};
  inputs.insert(inputs.end(), args.ops.begin(), args.ops.end());
  if (const int refused = refuse_outputs_over_inputs("convert", inputs, {args.output})) return refused;
  Problems problems;
  if (!inputs_within_budget(inputs, budget::kCommandBytes, problems)) return report(problems);
  auto doc = read_document_file(args.input, problems);
  std::vector<Operation> extra;
  for (const std::string& f : args.ops)
    if (auto ops = read_ops_file(f, problems)) extra.insert(extra.end(), ops->begin(), ops->end());
  if (!doc || !problems.empty()) return report(problems);
  doc->operations.insert(doc->operations.end(), extra.begin(), extra.end());
  OutputSet files;
  if (!files.stage(args.output, svg ? write_document_svg(*doc) : write_document_json(*doc), problems))
    return report(problems);
  return finish_outputs(files, "", problems, "convert");
}

}  // namespace orchid::cli

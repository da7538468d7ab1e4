// Fuzz target for the whole of `orchidc build` but the files: any bytes are read as a
// document (from memory), built into a flower under the work budget (base/budget.h) and
// written as GLB and as the analysis, JSON and SVG. Never a crash, a sanitizer report,
// a hang or a blown memory limit (scripts/fuzz runs it with -rss_limit_mb and -timeout):
// the budget is what makes every input finish fast. It runs at a tenth of the command's
// budget so that each input stays short; scripts/measure-budgets times the full budget.
#include <cstddef>
#include <cstdint>
#include <string>

#include "base/budget.h"
#include "document/read_document.h"
#include "export/analysis_writer.h"
#include "export/gltf_writer.h"
#include "flower/flower.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace orchid;
  Problems problems;
  auto doc = read_document(SourceFile("fuzz.json", std::string(reinterpret_cast<const char*>(data), size)), problems);
  if (doc) {
    BuildLimits limits;
    limits.max_points = budget::kCommandPoints / 10;
    limits.max_triangles = budget::kCommandTriangles / 10;
    if (auto flower = build_flower(*doc, problems, limits)) {
      (void)write_gltf(*flower, GltfContainer::Binary, problems);
      (void)write_analysis_json(*flower);
      (void)write_analysis_svg(*flower);
    }
  }
  for (const Problem& p : problems.list()) (void)format_problem(p);
  return 0;
}

// A whole flower, document to posed parts, for each species sample: reading, surfaces,
// fold analysis, folds and poses (no output). scripts/time_process.py times the whole
// process against `assimp info` reading the result; this is the part that is orchidc's.
#include <benchmark/benchmark.h>

#include <string>

#include "document/read_document.h"
#include "flower/flower.h"

#ifndef ORCHID_SOURCE_DIR
#error "ORCHID_SOURCE_DIR must name the checkout, for the samples"
#endif

namespace orchid {
namespace {

void BM_BuildFlower(benchmark::State& state, const std::string& sample) {
  Problems problems;
  const auto doc = read_document_file(std::string(ORCHID_SOURCE_DIR) + "/samples/" + sample, problems);
  if (!doc) {
    state.SkipWithError("the sample does not read");
    return;
  }
  std::size_t vertices = 0;
  BuildLimits as_build;  // as `orchidc build` does: the stretch figures are the analysis's
  as_build.fold_stretch = false;
  for (auto _ : state) {
    auto flower = build_flower(*doc, problems, as_build);
    vertices = 0;
    for (const Part& p : flower->parts) vertices += p.mesh.positions.size();
    benchmark::DoNotOptimize(flower);
  }
  state.counters["vertices"] = static_cast<double>(vertices);
}
BENCHMARK_CAPTURE(BM_BuildFlower, phalaenopsis, std::string("phalaenopsis.json"))->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_BuildFlower, cattleya, std::string("cattleya.json"))->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_BuildFlower, paphiopedilum, std::string("paphiopedilum.json"))->Unit(benchmark::kMillisecond);

}  // namespace
}  // namespace orchid

// Fold analysis against outline size: near linear after the n log n triangulation.
#include <benchmark/benchmark.h>

#include "bench_shapes.h"
#include "cutout/fold_analysis.h"
#include "preprocess/outline.h"

namespace orchid {
namespace {

void BM_AnalyzeFolds(benchmark::State& state) {
  const auto input = bench::wavy_outline(static_cast<std::size_t>(state.range(0)));
  const auto ring = std::get<PreparedOutline>(prepare_outline(input, bench::spacing_for(input))).ring;
  for (auto _ : state) benchmark::DoNotOptimize(analyze_folds(ring, {0, 0}));
  state.SetComplexityN(state.range(0));
}
BENCHMARK(BM_AnalyzeFolds)->RangeMultiplier(10)->Range(1000, 100000)->Unit(benchmark::kMillisecond)->Complexity(benchmark::oNLogN);

}  // namespace
}  // namespace orchid

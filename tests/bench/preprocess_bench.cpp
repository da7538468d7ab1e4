// Stroke preprocessing (sculpture paper 6.3) against outline size: it must grow like
// n log n (the simplicity test is a sweep).
#include <benchmark/benchmark.h>

#include "bench_shapes.h"
#include "geometry/polyline.h"
#include "preprocess/outline.h"

namespace orchid {
namespace {

void BM_PrepareOutline(benchmark::State& state) {
  const auto ring = bench::wavy_outline(static_cast<std::size_t>(state.range(0)));
  const double spacing = bench::spacing_for(ring);
  for (auto _ : state) benchmark::DoNotOptimize(prepare_outline(ring, spacing));
  state.SetComplexityN(state.range(0));
}
BENCHMARK(BM_PrepareOutline)->RangeMultiplier(10)->Range(1000, 1000000)->Unit(benchmark::kMillisecond)->Complexity(benchmark::oNLogN);

// A hand-drawn stroke at its default spacing, smoothing (preprocess/smooth_stroke.h) included.
void BM_PrepareJitteryCircle(benchmark::State& state) {
  const auto ring = bench::jittery_circle(static_cast<std::size_t>(state.range(0)));
  for (auto _ : state) benchmark::DoNotOptimize(prepare_outline(ring, default_spacing(ring)));
  state.SetComplexityN(state.range(0));
}
BENCHMARK(BM_PrepareJitteryCircle)->Arg(2000)->Arg(20000)->Unit(benchmark::kMillisecond);

void BM_DouglasPeucker(benchmark::State& state) {
  const auto ring = bench::wavy_outline(static_cast<std::size_t>(state.range(0)));
  const double tolerance = bench::spacing_for(ring) / 10;
  for (auto _ : state) benchmark::DoNotOptimize(douglas_peucker_ring(ring, tolerance));
  state.SetComplexityN(state.range(0));
}
BENCHMARK(BM_DouglasPeucker)->RangeMultiplier(10)->Range(1000, 1000000)->Unit(benchmark::kMillisecond)->Complexity(benchmark::oNLogN);

void BM_ResampleRing(benchmark::State& state) {
  const auto ring = bench::wavy_outline(static_cast<std::size_t>(state.range(0)));
  const double spacing = bench::spacing_for(ring);
  for (auto _ : state) benchmark::DoNotOptimize(resample_ring(ring, spacing));
  state.SetComplexityN(state.range(0));
}
BENCHMARK(BM_ResampleRing)->RangeMultiplier(10)->Range(1000, 1000000)->Unit(benchmark::kMillisecond)->Complexity(benchmark::oN);

}  // namespace
}  // namespace orchid

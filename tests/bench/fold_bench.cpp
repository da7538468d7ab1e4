// Fold analysis against outline size: near linear after the n log n triangulation.
#include <benchmark/benchmark.h>

#include "bench_shapes.h"
#include "cutout/fold_analysis.h"
#include "preprocess/outline.h"
#include "sculpt/fold.h"

#include <cmath>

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

namespace orchid {
namespace {

// Folding a mesh of n vertices (half of them moving) by each law: linear in n.
void BM_ApplyFold(benchmark::State& state) {
  const auto n = static_cast<std::size_t>(state.range(0));
  const auto side = static_cast<std::size_t>(std::sqrt(static_cast<double>(n)));
  std::vector<Vec2> flat;
  std::vector<char> moving;
  for (std::size_t j = 0; j < side; ++j)
    for (std::size_t i = 0; i < side; ++i) {
      flat.push_back({40.0 * i / side - 20, 40.0 * j / side});
      moving.push_back(flat.back().x > 0);
    }
  FoldSpec f;
  f.direction = {0, 1};
  f.normal = {1, 0};
  f.angle = 1.2;
  f.law = state.range(1) ? FoldLaw::Isometric : FoldLaw::Linear;
  f.arc = state.range(1) ? 0.7 : 0.5;  // the tabulated curve, not the closed form
  for (auto _ : state) {
    std::vector<Vec3> positions;
    positions.reserve(flat.size());
    for (Vec2 p : flat) positions.push_back({p.x, p.y, 0});
    apply_fold(f, flat, moving, positions);
    benchmark::DoNotOptimize(positions.data());
  }
  state.SetComplexityN(state.range(0));
}
BENCHMARK(BM_ApplyFold)->ArgsProduct({{10000, 100000, 1000000}, {0, 1}})->Unit(benchmark::kMillisecond);

}  // namespace
}  // namespace orchid

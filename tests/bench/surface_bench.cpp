// Bicubic B-spline tessellation from 10 x 10 to 300 x 300: linear in the vertices.
#include <benchmark/benchmark.h>

#include <cmath>

#include "surface/bspline.h"

namespace orchid {
namespace {

void BM_TessellateBSpline(benchmark::State& state) {
  std::vector<Vec3> p;
  for (int r = 0; r < 8; ++r)
    for (int c = 0; c < 8; ++c) p.push_back({1.0 * c, 1.0 * r, std::sin(c * 0.9) * std::cos(r * 0.6)});
  const BSplineSurface s = BSplineSurface(8, 8, p).clamped();
  const auto n = static_cast<std::size_t>(state.range(0));
  for (auto _ : state) benchmark::DoNotOptimize(s.tessellate(n, n));
  state.SetComplexityN(state.range(0) * state.range(0));
}
BENCHMARK(BM_TessellateBSpline)->Arg(10)->Arg(30)->Arg(100)->Arg(300)->Unit(benchmark::kMillisecond)->Complexity(benchmark::oN);

}  // namespace
}  // namespace orchid

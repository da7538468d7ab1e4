// The profile labellum's tessellation against its ripple count (issue 11): the grid
// follows the ripple (8 samples a wave along the rim, 2 rows a wave), so the work grows
// about as the count squared past the 30 x 30 floor.
#include <benchmark/benchmark.h>

#include "surface/labellum.h"

namespace orchid {
namespace {

void BM_BuildLabellum(benchmark::State& state) {
  const std::vector<Vec2> profile{{-22, -2}, {-27, -18}, {-26, -38}, {-17, -53}, {0, -60},
                                  {17, -53}, {26, -38}, {27, -18}, {22, -2}};
  const int count = static_cast<int>(state.range(0));
  std::size_t triangles = 0;
  for (auto _ : state) {
    const Mesh3 m = build_labellum(profile, 4.2, count);
    triangles = m.triangles.size();
    benchmark::DoNotOptimize(m);
  }
  state.counters["triangles"] = static_cast<double>(triangles);
}
BENCHMARK(BM_BuildLabellum)->Arg(1)->Arg(8)->Arg(16)->Arg(32)->Arg(64)->Unit(benchmark::kMillisecond)->Repetitions(5)->ReportAggregatesOnly(true);

}  // namespace
}  // namespace orchid

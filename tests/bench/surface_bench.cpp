// Bicubic B-spline tessellation from 10 x 10 to 300 x 300 (linear in the vertices), and
// the column's inflation as its mesh grows.
#include <benchmark/benchmark.h>

#include <cmath>
#include <variant>

#include "cutout/teddy_pruning.h"
#include "preprocess/outline.h"
#include "surface/bspline.h"
#include "surface/column.h"
#include "surface/column_layout.h"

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

namespace orchid {
namespace {

// The column from a disc of radius 20 mm at finer and finer detail: the collar layout
// (CDT), the fold analysis whose chordal axis it inflates about, and the inflation.
// About N log N in the vertices: the distance to the ring is swept through the mesh.
void BM_BuildColumn(benchmark::State& state) {
  std::vector<Vec2> disc;
  for (int i = 0; i < 400; ++i) disc.push_back({20 * std::cos(i * M_PI / 200), 20 * std::sin(i * M_PI / 200)});
  const double spacing = 1.6 / static_cast<double>(state.range(0));
  const PreparedOutline outline = std::get<PreparedOutline>(prepare_outline(disc, spacing));
  std::size_t vertices = 0;
  for (auto _ : state) {
    const Mesh3 body = build_column(column_layout(outline.ring, outline.spacing), teddy_triangulation(outline.ring), 0);
    vertices = body.positions.size();
    benchmark::DoNotOptimize(body);
  }
  state.counters["vertices"] = static_cast<double>(vertices);
  state.SetComplexityN(static_cast<std::int64_t>(vertices));
}
BENCHMARK(BM_BuildColumn)->Arg(1)->Arg(2)->Arg(4)->Arg(8)->Unit(benchmark::kMillisecond)->Complexity(benchmark::oNLogN);

}  // namespace
}  // namespace orchid

// Triangulation (sculpture paper 6.1, 6.6) against outline size: n log n with the
// constraints inserted the DESIGN.md way; the polyline-constraint way, which locates
// every point in turn, is measured to 1e5 points, for the ratio.
#include <benchmark/benchmark.h>

#include "bench_shapes.h"
#include "cutout/cutout_surface.h"
#include "cutout/lattice.h"
#include "cgal/triangulate.h"
#include "preprocess/outline.h"

namespace orchid {
namespace {

void BM_TriangulateBoundary(benchmark::State& state) {
  const auto ring = bench::wavy_outline(static_cast<std::size_t>(state.range(0)));
  for (auto _ : state) benchmark::DoNotOptimize(triangulate_ring(ring));
  state.SetComplexityN(state.range(0));
}
BENCHMARK(BM_TriangulateBoundary)->RangeMultiplier(10)->Range(1000, 1000000)->Unit(benchmark::kMillisecond)->Complexity(benchmark::oNLogN);

void BM_TriangulateBoundaryPolylineConstraint(benchmark::State& state) {
  const auto ring = bench::wavy_outline(static_cast<std::size_t>(state.range(0)));
  for (auto _ : state) benchmark::DoNotOptimize(triangulate_ring_as_polyline_constraint(ring));
  state.SetComplexityN(state.range(0));
}
// At 1e5 points one run takes tens of seconds: three single runs are enough for a median.
BENCHMARK(BM_TriangulateBoundaryPolylineConstraint)->RangeMultiplier(10)->Range(1000, 10000)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_TriangulateBoundaryPolylineConstraint)->Arg(100000)->Iterations(1)->Repetitions(3)->Unit(benchmark::kMillisecond);

// The whole cutout surface: outline plus an interior lattice whose spacing is chosen so
// that the interior holds about as many points as the outline (at the outline's own
// spacing a 1e5-point outline would carry about 1e9 interior points).
void BM_CutoutSurface(benchmark::State& state) {
  const auto n = static_cast<std::size_t>(state.range(0));
  const auto input = bench::wavy_outline(n);
  const double spacing = bench::spacing_for(input);
  const auto ring = std::get<PreparedOutline>(prepare_outline(input, spacing)).ring;
  // A lattice of side s over area A has about A / (0.87 s^2) points; pick s for ~n points.
  const double area = 0.5 * 1.09 * M_PI * 400;  // the wavy outline's area, mm^2
  const double lattice = std::sqrt(area / (0.866 * static_cast<double>(n)));
  for (auto _ : state) benchmark::DoNotOptimize(triangulate_ring(ring, interior_lattice(ring, lattice, 0.5 * lattice)));
  state.SetComplexityN(state.range(0));
}
BENCHMARK(BM_CutoutSurface)->RangeMultiplier(10)->Range(1000, 1000000)->Unit(benchmark::kMillisecond)->Complexity(benchmark::oNLogN);

// The cutout build (cutout/cutout_surface.h) with a part's hinges as constraints against
// the same build without: two straight lines across the petal and a curved crease of 16
// segments, clipped, divided at the spacing and kept clear of the lattice (issue 11 asks
// for at most 1.2 x the build without, in the same run). The lattice spacing is chosen as
// in BM_CutoutSurface.
std::vector<std::vector<Vec2>> bench_hinges() {
  std::vector<Vec2> curve;
  for (int k = 0; k <= 16; ++k) {
    const double a = -0.9 + 1.8 * k / 16.0;
    curve.push_back({-30 + 45 * std::cos(a), 45 * std::sin(a)});
  }
  return {{{-40, 0.3}, {40, 0.3}}, {{-2.1, -40}, {1.7, 40}}, curve};
}

void cutout_build(benchmark::State& state, bool hinged) {
  const auto n = static_cast<std::size_t>(state.range(0));
  const auto input = bench::wavy_outline(n);
  const auto ring = std::get<PreparedOutline>(prepare_outline(input, bench::spacing_for(input))).ring;
  const double area = 0.5 * 1.09 * M_PI * 400;
  const double lattice = std::sqrt(area / (0.866 * static_cast<double>(n)));
  const std::vector<std::vector<Vec2>> hinges = hinged ? bench_hinges() : std::vector<std::vector<Vec2>>{};
  std::size_t vertices = 0;
  for (auto _ : state) {
    const FlatMesh mesh = build_cutout_surface(ring, lattice, hinges);
    vertices = mesh.vertices.size();
    benchmark::DoNotOptimize(mesh);
  }
  state.counters["vertices"] = static_cast<double>(vertices);
  state.SetComplexityN(state.range(0));
}
void BM_CutoutBuild(benchmark::State& state) { cutout_build(state, false); }
void BM_CutoutBuildHinged(benchmark::State& state) { cutout_build(state, true); }
BENCHMARK(BM_CutoutBuild)->RangeMultiplier(10)->Range(1000, 100000)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_CutoutBuildHinged)->RangeMultiplier(10)->Range(1000, 100000)->Unit(benchmark::kMillisecond);

}  // namespace
}  // namespace orchid

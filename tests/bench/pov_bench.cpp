// Scene writing against mesh size: it must stay linear in the vertices.
#include <benchmark/benchmark.h>

#include <cmath>

#include "export/pov_writer.h"

namespace orchid {
namespace {

// A flower of one part: a wavy square grid of about n vertices.
Flower grid_flower(std::size_t n) {
  const auto side = static_cast<std::uint32_t>(std::sqrt(static_cast<double>(n)));
  Part part;
  part.id = "grid";
  for (std::uint32_t j = 0; j < side; ++j)
    for (std::uint32_t i = 0; i < side; ++i) {
      const double x = 40.0 * i / side, y = 40.0 * j / side;
      part.mesh.positions.push_back({x, y, std::sin(x / 5) * std::cos(y / 7)});
      part.mesh.normals.push_back({0, 0, 1});
      part.mesh.uvs.push_back({1.0 * i / side, 1.0 * j / side});
    }
  for (std::uint32_t j = 0; j + 1 < side; ++j)
    for (std::uint32_t i = 0; i + 1 < side; ++i) {
      const std::uint32_t a = j * side + i;
      part.mesh.triangles.push_back({a, a + 1, a + side + 1});
      part.mesh.triangles.push_back({a, a + side + 1, a + side});
    }
  Flower f;
  f.name = "grid";
  f.parts.push_back(std::move(part));
  return f;
}

void BM_WritePov(benchmark::State& state) {
  const Flower f = grid_flower(static_cast<std::size_t>(state.range(0)));
  std::size_t bytes = 0;
  for (auto _ : state) {
    const std::string scene = write_pov(f, {});
    bytes = scene.size();
    benchmark::DoNotOptimize(scene.data());
  }
  state.SetComplexityN(state.range(0));
  state.SetBytesProcessed(static_cast<std::int64_t>(bytes) * state.iterations());
}
BENCHMARK(BM_WritePov)->RangeMultiplier(10)->Range(1000, 1000000)->Unit(benchmark::kMillisecond)->Complexity(benchmark::oN);

}  // namespace
}  // namespace orchid

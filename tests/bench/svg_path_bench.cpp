// Flattening SVG path data (document/svg_path) as Inkscape writes it, at the tolerance an
// SVG drawing is read to: the cost of an SVG's every path, against its command count.
#include <benchmark/benchmark.h>

#include <string>
#include <vector>

#include "document/svg_path.h"
#include "inkscape_path.h"

namespace orchid {
namespace {

void BM_FlattenInkscapePath(benchmark::State& state) {
  const std::string d = bench::inkscape_like_path(static_cast<int>(state.range(0)));
  const Affine y_up{1, 0, 0, -1, 0, 297};  // an A4 drawing in mm, y flipped
  std::size_t points = 0;
  for (auto _ : state) {
    std::vector<SvgSubpath> out;
    SvgSyntaxError error;
    benchmark::DoNotOptimize(flatten_svg_path(d, y_up, {0.01, 0}, out, error));
    points = 0;
    for (const SvgSubpath& s : out) points += s.points.size();
  }
  state.counters["points"] = static_cast<double>(points);
  state.SetComplexityN(state.range(0));
}
BENCHMARK(BM_FlattenInkscapePath)->RangeMultiplier(4)->Range(50, 3200)->Complexity(benchmark::oN);

}  // namespace
}  // namespace orchid

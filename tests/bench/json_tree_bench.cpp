// The located JSON tree (document/json_tree) against document size: every document is
// parsed through it, so its throughput bounds how fast a file at the byte budget is
// read or refused (README "Work budget"). It must grow linearly.
#include <benchmark/benchmark.h>

#include <string>

#include "base/problems.h"
#include "base/source_file.h"
#include "document/json_tree.h"

namespace orchid {
namespace {

// A document of about `bytes` bytes: one cutout whose outline is a long stroke of
// small numbers, the shape of the largest file the byte budget admits.
std::string document_of(std::size_t bytes) {
  std::string text = R"({"format": "orchid/1", "components": [{"id": "a", "kind": "cutout", "outline": [)";
  for (std::size_t i = 0; text.size() < bytes; ++i) {
    if (i) text += ',';
    text += '[' + std::to_string(i % 997) + ".25," + std::to_string(i % 89) + ".5]";
  }
  return text + "]}]}";
}

void BM_ParseJson(benchmark::State& state) {
  const SourceFile source("bench.json", document_of(static_cast<std::size_t>(state.range(0)) << 20));
  JsonLimits limits;
  limits.max_values = 1u << 30;  // the throughput, not the refusal
  for (auto _ : state) {
    Problems problems;
    benchmark::DoNotOptimize(parse_json(source, problems, limits));
  }
  state.SetBytesProcessed(static_cast<std::int64_t>(state.iterations()) * static_cast<std::int64_t>(source.text().size()));
  state.SetComplexityN(state.range(0));
}
BENCHMARK(BM_ParseJson)->RangeMultiplier(4)->Range(1, 16)->Unit(benchmark::kMillisecond)->Complexity(benchmark::oN);

}  // namespace
}  // namespace orchid

// Fuzz target for the SVG reader (document/read_svg.h) and everything it feeds, with the
// budgets fuzz_document keeps: any bytes must give a document or problems, never a
// crash, a hang or a sanitizer report. Every input is read as SVG, whatever its first
// byte, so that the XML, the attribute scanner, the path data and the mapping all meet it.
#include <cstddef>
#include <cstdint>
#include <string>

#include "document/read_svg.h"
#include "flower/flower.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace orchid;
  Problems problems;
  ReadLimits limits;
  limits.max_stroke_points = 20000;  // keep each run short; the limits themselves are tested elsewhere
  auto doc = read_svg(SourceFile("fuzz.svg", std::string(reinterpret_cast<const char*>(data), size)), problems, limits);
  if (doc) {
    BuildLimits build;
    build.max_outline_points = 2e4;
    build.max_surface_points = 2e4;
    build_flower(*doc, problems, build);
  }
  for (const Problem& p : problems.list()) (void)format_problem(p);
  return 0;
}

// Fuzz target for the SVG reader (document/read_svg.h) and everything it feeds, with the
// budgets fuzz_document keeps (fuzz_budgets.h): any bytes must give a document or
// problems, never a crash, a hang or a sanitizer report. Every input is read as SVG,
// whatever its first byte, so that the XML, the attribute scanner, the path data and the
// mapping all meet it.
#include <cstddef>
#include <cstdint>
#include <string>

#include "document/read_svg.h"
#include "fuzz_budgets.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace orchid;
  Problems problems;
  const std::string text(reinterpret_cast<const char*>(data), size);
  fuzz::build_and_report(read_svg(SourceFile("fuzz.svg", text), problems, fuzz::read_limits()), problems);
  return 0;
}

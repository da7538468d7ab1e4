// Fuzz target for the document reader and everything it feeds: any bytes must give a
// document or problems, never a crash, a hang or a sanitizer report.
#include <cstddef>
#include <cstdint>
#include <string>

#include "document/read_document.h"
#include "fuzz_budgets.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace orchid;
  Problems problems;
  const std::string text(reinterpret_cast<const char*>(data), size);
  fuzz::build_and_report(read_document(SourceFile("fuzz.json", text), problems, fuzz::read_limits()), problems);
  return 0;
}

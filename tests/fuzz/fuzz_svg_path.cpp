// Fuzz target for the SVG attribute parsers: any bytes, read as path data (flattened
// under a budget, straight and through a skewing map), as a transform list, as a number
// list and as a length, must give an answer, never a crash, a hang or a sanitizer report,
// and every answer must keep its contract (aborts otherwise): finite points within the
// budget, one offset a point inside the text, no point repeated next to itself, an
// error's offset inside the text and a message.
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <string_view>
#include <vector>

#include "document/svg_length.h"
#include "document/svg_path.h"
#include "document/svg_transform.h"

namespace {

using namespace orchid;

void check(bool condition) {
  if (!condition) std::abort();
}

void check_error(const SvgSyntaxError& error, std::string_view text) {
  check(error.offset <= text.size());
  check(!error.message.empty());
}

void flatten(std::string_view d, const Affine& to_canvas) {
  constexpr std::size_t kMaxPoints = 100000;
  std::vector<SvgSubpath> out;
  SvgSyntaxError error;
  if (!flatten_svg_path(d, to_canvas, {0.01, kMaxPoints}, out, error)) return check_error(error, d);
  std::size_t total = 0;
  for (const SvgSubpath& s : out) {
    check(!s.points.empty() && s.points.size() == s.offsets.size());
    for (std::size_t i = 0; i < s.points.size(); ++i) {
      check(std::isfinite(s.points[i].x) && std::isfinite(s.points[i].y) && s.offsets[i] < d.size());
      if (i > 0) check(s.points[i] != s.points[i - 1]);
    }
    total += s.points.size();
  }
  check(total <= kMaxPoints);
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string_view text(reinterpret_cast<const char*>(data), size);
  flatten(text, Affine{});
  flatten(text, Affine{2, 0.5, -3, 0.25, 100, -7});
  SvgSyntaxError error;
  if (!parse_svg_transform(text, error)) check_error(error, text);
  if (const auto n = parse_svg_numbers(text, error, 1000)) {
    check(n->size() <= 1000);
  } else {
    check_error(error, text);
  }
  if (!parse_svg_length(text, error)) check_error(error, text);
  return 0;
}

// SVG 1.1 transform lists (section 7.6): "transform-list: wsp* transforms? wsp*", the
// transforms separated by comma-wsp+, each a name, wsp*, and its numbers in parentheses
// separated by comma-wsp. Section 7.4 gives each one's matrix; a list applies its last
// transform first ("translate(10) scale(2)" maps p to 10 + 2p), so the list's map is the
// product of its transforms from left to right.
#include "document/svg_transform.h"

#include <array>
#include <cmath>
#include <string>

#include "base/quote.h"
#include "document/degrees.h"
#include "document/svg_scanner.h"

namespace orchid {

namespace {

struct TransformKind {
  std::string_view name;
  int min_count, max_count;
  std::string_view counts;  // as a message says them
};

constexpr std::array<TransformKind, 6> kKinds{{{"matrix", 6, 6, "6 numbers"},
                                               {"translate", 1, 2, "1 or 2 numbers"},
                                               {"scale", 1, 2, "1 or 2 numbers"},
                                               {"rotate", 1, 3, "1 or 3 numbers"},
                                               {"skewX", 1, 1, "1 number"},
                                               {"skewY", 1, 1, "1 number"}}};

bool is_letter(char c) { return (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z'); }

// Section 7.4's matrix for one transform and its numbers.
Affine transform_matrix(std::string_view name, const std::array<double, 6>& n, int count) {
  if (name == "matrix") return {n[0], n[1], n[2], n[3], n[4], n[5]};
  if (name == "translate") return {1, 0, 0, 1, n[0], count == 2 ? n[1] : 0};
  if (name == "scale") return {n[0], 0, 0, count == 2 ? n[1] : n[0], 0, 0};
  if (name == "skewX") return {1, 0, std::tan(n[0] * (M_PI / 180)), 1, 0, 0};
  if (name == "skewY") return {1, std::tan(n[0] * (M_PI / 180)), 0, 1, 0, 0};
  const SinCos r = sincos_degrees(n[0]);  // rotate(a [cx cy]) = translate(c) rotate(a) translate(-c)
  const Affine turn{r.cos, r.sin, -r.sin, r.cos, 0, 0};
  if (count == 1) return turn;
  return Affine{1, 0, 0, 1, n[1], n[2]} * turn * Affine{1, 0, 0, 1, -n[1], -n[2]};
}

// Reads "(numbers)" after a transform's name; `count` is how many there were.
bool read_arguments(SvgScanner& in, const TransformKind& kind, std::size_t name_offset, std::array<double, 6>& n,
                    int& count, SvgSyntaxError& error) {
  in.skip_space();
  if (in.peek() != '(') return svg_fail(error, in.offset(), "expected '(' after '" + std::string(kind.name) + "'");
  in.advance();
  in.skip_space();
  count = 0;
  while (in.peek() != ')') {
    if (count > 0) in.skip_separator();
    if (in.peek() == ')' && count > 0) return svg_fail(error, in.offset(), "expected a number before ')'");
    if (in.at_end()) return svg_fail(error, in.offset(), "expected ')' to close '" + std::string(kind.name) + "('");
    if (count == kind.max_count)
      return svg_fail(error, name_offset, "'" + std::string(kind.name) + "' takes " + std::string(kind.counts));
    if (!in.number(n[count], error)) return false;
    ++count;
    in.skip_space();
  }
  in.advance();
  if (count < kind.min_count || (kind.name == "rotate" && count == 2))
    return svg_fail(error, name_offset, "'" + std::string(kind.name) + "' takes " + std::string(kind.counts) +
                                            ", found " + std::to_string(count));
  return true;
}

}  // namespace

std::optional<Affine> parse_svg_transform(std::string_view text, SvgSyntaxError& error) {
  SvgScanner in(text);
  Affine result;
  in.skip_space();
  bool first = true;
  while (!in.at_end()) {
    if (!first && in.skip_separator() && in.at_end()) {
      svg_fail(error, in.offset(), "expected a transform after ','");
      return std::nullopt;
    }
    first = false;
    const std::size_t name_offset = in.offset();
    while (is_letter(in.peek())) in.advance();
    const std::string_view name = text.substr(name_offset, in.offset() - name_offset);
    const TransformKind* kind = nullptr;
    for (const TransformKind& k : kKinds)
      if (k.name == name) kind = &k;
    if (!kind) {
      svg_fail(error, name_offset, name.empty() ? "expected a transform, found " + in.quoted_char()
                                                : quoted_input(name) + " is not an SVG transform");
      return std::nullopt;
    }
    std::array<double, 6> n{};
    int count = 0;
    if (!read_arguments(in, *kind, name_offset, n, count, error)) return std::nullopt;
    result = result * transform_matrix(name, n, count);
    if (!std::isfinite(result.a) || !std::isfinite(result.b) || !std::isfinite(result.c) ||
        !std::isfinite(result.d) || !std::isfinite(result.e) || !std::isfinite(result.f)) {
      svg_fail(error, name_offset, "the transform's numbers are too large");
      return std::nullopt;
    }
    in.skip_space();
  }
  return result;
}

}  // namespace orchid

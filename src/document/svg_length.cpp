// SVG 1.1 lengths (section 4.2: "length ::= number ('em' | 'ex' | 'px' | 'in' | 'cm' |
// 'mm' | 'pt' | 'pc' | '%')?") and the number lists of viewBox (section 7.7) and
// points (section 9.7.1). The units' sizes are CSS's (section 7.10): 96 px, 72 pt and
// 6 pc to the inch, an inch 25.4 mm. Units are read without regard to case, as CSS does.
#include "document/svg_length.h"

#include <array>
#include <string>

#include "base/quote.h"
#include "document/svg_scanner.h"

namespace orchid {

namespace {

struct UnitName {
  std::string_view name;
  SvgUnit unit;
};

constexpr std::array<UnitName, 9> kUnits{{{"px", SvgUnit::Px},
                                          {"mm", SvgUnit::Mm},
                                          {"cm", SvgUnit::Cm},
                                          {"in", SvgUnit::In},
                                          {"pt", SvgUnit::Pt},
                                          {"pc", SvgUnit::Pc},
                                          {"%", SvgUnit::Percent},
                                          {"em", SvgUnit::Em},
                                          {"ex", SvgUnit::Ex}}};

bool same_letters(std::string_view a, std::string_view b) {
  if (a.size() != b.size()) return false;
  for (std::size_t i = 0; i < a.size(); ++i) {
    const char x = (a[i] >= 'A' && a[i] <= 'Z') ? static_cast<char>(a[i] - 'A' + 'a') : a[i];
    if (x != b[i]) return false;
  }
  return true;
}

}  // namespace

std::optional<SvgLength> parse_svg_length(std::string_view text, SvgSyntaxError& error) {
  SvgScanner in(text);
  in.skip_space();
  SvgLength out;
  if (!in.number(out.value, error)) return std::nullopt;
  const std::size_t unit_offset = in.offset();
  while (!in.at_end() && in.peek() != ' ' && in.peek() != '\t' && in.peek() != '\r' && in.peek() != '\n') in.advance();
  const std::string_view unit = text.substr(unit_offset, in.offset() - unit_offset);
  in.skip_space();
  if (!in.at_end()) {
    svg_fail(error, in.offset(), "expected the end of the length, found " + quoted_input(text.substr(in.offset())));
    return std::nullopt;
  }
  if (unit.empty()) return out;
  for (const UnitName& u : kUnits) {
    if (same_letters(unit, u.name)) {
      out.unit = u.unit;
      return out;
    }
  }
  svg_fail(error, unit_offset, quoted_input(unit) + " is not an SVG unit (px, mm, cm, in, pt, pc, %, em, ex)");
  return std::nullopt;
}

std::optional<double> svg_unit_mm(SvgUnit unit) {
  switch (unit) {
    case SvgUnit::None:
    case SvgUnit::Px: return 25.4 / 96;
    case SvgUnit::Mm: return 1.0;
    case SvgUnit::Cm: return 10.0;
    case SvgUnit::In: return 25.4;
    case SvgUnit::Pt: return 25.4 / 72;
    case SvgUnit::Pc: return 25.4 / 6;
    case SvgUnit::Percent:
    case SvgUnit::Em:
    case SvgUnit::Ex: return std::nullopt;
  }
  return std::nullopt;
}

std::optional<std::vector<double>> parse_svg_numbers(std::string_view text, SvgSyntaxError& error,
                                                     std::size_t max_count) {
  SvgScanner in(text);
  std::vector<double> out;
  in.skip_space();
  while (!in.at_end()) {
    if (max_count != 0 && out.size() == max_count) {
      svg_fail(error, in.offset(), "more than " + std::to_string(max_count) + " numbers");
      return std::nullopt;
    }
    double value = 0;
    if (!in.number(value, error)) return std::nullopt;
    out.push_back(value);
    if (in.skip_separator() && in.at_end()) {
      svg_fail(error, in.offset(), "expected a number after ','");
      return std::nullopt;
    }
  }
  return out;
}

}  // namespace orchid

// SVG lengths and number lists: the root's width and height ("210mm", "8.5in", "600",
// "600px", "12pt", "2cm"), viewBox, and the coordinates of polyline/polygon points.
#pragma once

#include <optional>
#include <string_view>
#include <vector>

#include "document/svg_syntax.h"

namespace orchid {

enum class SvgUnit { None, Px, Mm, Cm, In, Pt, Pc, Percent, Em, Ex };

struct SvgLength {
  double value = 0;
  SvgUnit unit = SvgUnit::None;
};

// A single length; nullopt with `error` set otherwise (non-finite numbers refused).
std::optional<SvgLength> parse_svg_length(std::string_view text, SvgSyntaxError& error);
// Millimetres in one unit: px and None are 96 to the inch; nullopt for %, em and ex.
std::optional<double> svg_unit_mm(SvgUnit unit);
// Numbers separated by commas and/or white space (viewBox, points); nullopt with
// `error` set on anything else, or past `max_count` numbers (0 = no limit).
std::optional<std::vector<double>> parse_svg_numbers(std::string_view text, SvgSyntaxError& error,
                                                     std::size_t max_count = 0);

}  // namespace orchid

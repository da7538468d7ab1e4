// Colours from "#rrggbb" or "#rgb" sRGB to linear RGB (IEC 61966-2-1), since glTF and
// POV-Ray with assumed_gamma 1 want linear colours.
#include "document/color.h"

#include <algorithm>
#include <cctype>
#include <cmath>

namespace orchid {
namespace {

bool is_hex_color(const std::string& s) {
  return (s.size() == 4 || s.size() == 7) && s[0] == '#' &&
         std::all_of(s.begin() + 1, s.end(), [](char c) { return std::isxdigit(static_cast<unsigned char>(c)) != 0; });
}

}  // namespace

double srgb_to_linear(double c) { return c <= 0.04045 ? c / 12.92 : std::pow((c + 0.055) / 1.055, 2.4); }

std::optional<Color> color_from_hex(const std::string& hex) {
  if (!is_hex_color(hex)) return std::nullopt;
  std::string digits = hex.substr(1);
  if (digits.size() == 3) digits = {digits[0], digits[0], digits[1], digits[1], digits[2], digits[2]};
  auto channel = [&](int i) {
    return srgb_to_linear(std::stoi(digits.substr(static_cast<std::size_t>(2 * i), 2), nullptr, 16) / 255.0);
  };
  return Color{channel(0), channel(1), channel(2)};
}

std::string color_to_hex(const Color& c) {
  static const char* const digits = "0123456789abcdef";
  std::string hex = "#";
  for (double linear : {c.r, c.g, c.b}) {
    int best = 0;
    for (int v = 1; v < 256; ++v)
      if (std::fabs(srgb_to_linear(v / 255.0) - linear) < std::fabs(srgb_to_linear(best / 255.0) - linear)) best = v;
    hex += digits[best / 16];
    hex += digits[best % 16];
  }
  return hex;
}

}  // namespace orchid

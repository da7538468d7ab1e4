// Colours: what the writers want, linear RGB (glTF, and POV-Ray with assumed_gamma 1),
// and its conversion from the sRGB "#rrggbb" a document is written in.
#pragma once

#include <optional>
#include <string>

namespace orchid {

// Linear RGB in [0, 1].
struct Color {
  double r = 1, g = 1, b = 1;
};

// One sRGB channel, from 0 to 1, in linear light (IEC 61966-2-1).
double srgb_to_linear(double c);

// The linear colour of "#rrggbb" or "#rgb" (hexadecimal sRGB, either case); nullopt
// for anything else.
std::optional<Color> color_from_hex(const std::string& hex);

// "#rrggbb" (lower case) whose color_from_hex is `c`, each channel the 8-bit sRGB value
// nearest it in linear light: exact for every colour color_from_hex makes.
std::string color_to_hex(const Color& c);

}  // namespace orchid

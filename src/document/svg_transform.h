// SVG 1.1 transform lists (section 7.6): matrix, translate, scale, rotate (with and
// without its centre), skewX, skewY, separated by commas or white space, composed left
// to right as SVG says.
#pragma once

#include <optional>
#include <string_view>

#include "document/affine.h"
#include "document/svg_syntax.h"

namespace orchid {

// The transform list's map; nullopt with `error` set when the text is not one.
// An empty or all-white-space list is the identity.
std::optional<Affine> parse_svg_transform(std::string_view text, SvgSyntaxError& error);

}  // namespace orchid

// Whether an SVG element is drawn (SVG 1.1 sections 14.3.5 and 6.4): display:none hides
// the element and all inside it; visibility:hidden (or collapse) hides the element, and
// is inherited, though a child may say visibility:visible again. Each property comes
// from its presentation attribute or, overriding it, from the `style` attribute.
#pragma once

#include <optional>
#include <string>
#include <string_view>

#include "document/svg_tree.h"

namespace orchid {

// The value of the property `name` for `e`: from its style attribute if there, else its
// presentation attribute (a name in `style` matched in any case, as CSS does); trimmed,
// "!important" dropped; nullopt when neither says.
std::optional<std::string> svg_property(const SvgElement& e, std::string_view name);

// Whether display:none hides `e` (and so everything inside it).
bool svg_display_none(const SvgElement& e);
// The visibility of `e` given its parent's: false for hidden or collapse.
bool svg_visible(const SvgElement& e, bool parent_visible);

}  // namespace orchid

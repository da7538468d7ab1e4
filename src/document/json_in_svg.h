// A JSON text inside an SVG file (an orchid-ops/1 document in <metadata>, the modifiers
// of data-orchid-modifiers), read by the JSON reader with every problem placed at its
// line and column of the SVG: a copy of the JSON's bytes alone, of the same length, in
// which every XML reference (&quot;, &#123;: Inkscape writes a text's quotes as &quot;)
// is replaced by what it stands for, padded with spaces to the reference's length on the
// side outside any JSON string, so that each token keeps its place. The copy costs the
// length of the JSON, not of the file (a drawing has one region per component).
#pragma once

#include <cstddef>
#include <optional>

#include "base/source_file.h"
#include "document/json_tree.h"

namespace orchid {

// The JSON text at bytes [begin, end) of `svg`, decoded as above and parsed; its values'
// offsets are those of `svg` (a value that starts with a reference, such as &quot;,
// starts at the reference's '&'). The end of input is `end`.
std::optional<JsonValue> parse_json_in_svg(const SourceFile& svg, std::size_t begin, std::size_t end,
                                           Problems& problems, JsonLimits limits = {});

}  // namespace orchid

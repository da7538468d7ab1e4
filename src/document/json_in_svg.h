// A JSON text inside an SVG file (an orchid-ops/1 document in <metadata>, the modifiers
// of data-orchid-modifiers), made readable by the JSON reader with every problem placed
// at its line and column of the SVG: a copy of the SVG of the same length in which every
// byte outside the JSON is blanked (newlines kept), and every XML reference inside it
// (&quot;, &#123;: Inkscape writes a text's quotes as &quot;) replaced by what it stands
// for, padded with spaces to the reference's length on the side outside any JSON string,
// so that each token keeps its place.
#pragma once

#include <cstddef>

#include "base/source_file.h"

namespace orchid {

// The SVG `svg` with only its bytes [begin, end) kept, decoded as above.
SourceFile json_in_svg(const SourceFile& svg, std::size_t begin, std::size_t end);

}  // namespace orchid

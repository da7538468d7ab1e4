// What the SVG attribute parsers (path data, transforms, lengths) report when text is
// not what SVG 1.1 allows: the byte offset within the attribute's value and why. The
// SVG reader adds the attribute's own offset in the file, so a message names the file's
// line and column of the offending command or number.
#pragma once

#include <cstddef>
#include <string>

namespace orchid {

struct SvgSyntaxError {
  std::size_t offset = 0;  // within the attribute value
  std::string message;     // "unknown path command 'X'", "a number is not finite (1e999)", ...
};

}  // namespace orchid

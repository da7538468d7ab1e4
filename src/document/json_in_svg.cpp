// The blanked copy: references decoded in place, the JSON string state followed so that
// the padding of a reference never falls inside a string (only a reference in a string's
// content pads the string itself, and no id or key holds one).
#include "document/json_in_svg.h"

#include <string>
#include <string_view>

#include "document/xml_attributes.h"

namespace orchid {
namespace {

// Follows which bytes of a JSON text are inside a string.
struct StringState {
  bool inside = false, escaped = false;
  void step(char c) {
    if (!inside) {
      inside = c == '"';
    } else if (escaped) {
      escaped = false;
    } else if (c == '\\') {
      escaped = true;
    } else if (c == '"') {
      inside = false;
    }
  }
};

}  // namespace

SourceFile json_in_svg(const SourceFile& svg, std::size_t begin, std::size_t end) {
  const std::string& text = svg.text();
  std::string out(text.size(), ' ');
  for (std::size_t i = 0; i < text.size(); ++i)
    if (text[i] == '\n') out[i] = '\n';
  StringState state;
  for (std::size_t i = begin; i < end && i < text.size();) {
    const std::size_t semi = text[i] == '&' ? reference_end(text, i, end) : std::string::npos;
    const std::string decoded =
        semi != std::string::npos ? xml_reference_text(std::string_view(text).substr(i + 1, semi - i - 1)) : "";
    if (decoded.empty()) {
      state.step(text[i]);
      out[i] = text[i];
      ++i;
      continue;
    }
    const std::size_t length = semi + 1 - i;
    std::string put = decoded;
    if (!state.inside && (put == "\n" || put == "\t" || put == "\r")) put = " ";  // keep the lines as they are
    // Outside a string the padding comes first, so that an opening quote stands just
    // before its text; inside one the bytes come first, so that a closing quote stands
    // just after it (a reference in a string's content pads the string: no id holds one).
    const std::size_t at = state.inside ? i : i + length - put.size();
    for (char c : decoded) state.step(c);
    out.replace(at, put.size(), put);
    i += length;
  }
  return SourceFile(svg.path(), std::move(out));
}

}  // namespace orchid

// The decoded copy: references decoded in place, the JSON string state followed so that
// the padding of a reference never falls inside a string (only a reference in a string's
// content pads the string itself, and no id or key holds one).
#include "document/json_in_svg.h"

#include <algorithm>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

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

// The region decoded, and where a decoded token was moved from: the offset of its first
// byte in the copy and that of the reference's '&' (both in the SVG), in file order.
struct Decoded {
  std::string text;
  std::vector<std::pair<std::size_t, std::size_t>> moved;
};

Decoded decode(const std::string& text, std::size_t begin, std::size_t end) {
  end = std::min(end, text.size());
  begin = std::min(begin, end);
  Decoded d{text.substr(begin, end - begin), {}};
  StringState state;
  for (std::size_t i = begin; i < end;) {
    const std::size_t semi = text[i] == '&' ? reference_end(text, i, end) : std::string::npos;
    const std::string decoded =
        semi != std::string::npos ? xml_reference_text(std::string_view(text).substr(i + 1, semi - i - 1)) : "";
    if (decoded.empty()) {
      state.step(text[i]);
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
    if (!state.inside) d.moved.emplace_back(at, i);
    for (char c : decoded) state.step(c);
    d.text.replace(i - begin, length, std::string(length, ' '));
    d.text.replace(at - begin, put.size(), put);
    i += length;
  }
  return d;
}

// Every value and key that starts on a moved token is placed at its reference instead.
void place_moved(JsonValue& v, const std::vector<std::pair<std::size_t, std::size_t>>& moved) {
  auto back = [&](std::size_t& offset) {
    auto it = std::lower_bound(moved.begin(), moved.end(), std::make_pair(offset, std::size_t{0}));
    if (it != moved.end() && it->first == offset) offset = it->second;
  };
  back(v.offset);
  for (JsonValue& item : v.items) place_moved(item, moved);
  for (JsonMember& m : v.members) {
    back(m.key_offset);
    place_moved(m.value, moved);
  }
}

}  // namespace

std::optional<JsonValue> parse_json_in_svg(const SourceFile& svg, std::size_t begin, std::size_t end,
                                           Problems& problems, JsonLimits limits) {
  const Decoded d = decode(svg.text(), begin, end);
  auto root = parse_json(svg, d.text, std::min(begin, svg.text().size()), problems, limits);
  if (root && !d.moved.empty()) place_moved(*root, d.moved);
  return root;
}

}  // namespace orchid

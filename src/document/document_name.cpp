// A document's name: valid UTF-8 first (so that characters can be counted), then no
// control character nor U+FFFE/U+FFFF (XML's Char has none of them: a name must be
// writable into an SVG), then its length in characters.
#include "document/document_name.h"

#include <algorithm>

#include "base/utf8.h"
#include "document/format_limits.h"

namespace orchid {

std::string document_name_problem(std::string_view name) {
  if (auto bad = utf8_first_invalid(name)) return "\"name\" is not valid UTF-8 (at byte " + std::to_string(*bad) + ")";
  const auto control = std::find_if(name.begin(), name.end(),
                                    [](char ch) { return static_cast<unsigned char>(ch) < 0x20 || ch == 0x7F; });
  if (control != name.end())
    return "\"name\" has a control character (at byte " + std::to_string(control - name.begin()) + ")";
  // XML 1.0's Char has no U+FFFE nor U+FFFF (EF BF BE, EF BF BF), not even as a reference:
  // a name with one could not be written into an SVG that Inkscape opens.
  for (std::size_t i = name.find("\xEF\xBF"); i != std::string_view::npos; i = name.find("\xEF\xBF", i + 1))
    if (i + 2 < name.size() && (name[i + 2] == '\xBE' || name[i + 2] == '\xBF'))
      return "\"name\" has the noncharacter U+" + std::string(name[i + 2] == '\xBE' ? "FFFE" : "FFFF") +
             " (at byte " + std::to_string(i) + "), which XML and so SVG cannot hold";
  const std::size_t chars = utf8_length(name);
  if (chars == 0 || chars > format::kMaxNameChars)
    return "\"name\" must be 1 to " + std::to_string(format::kMaxNameChars) + " characters, not " +
           std::to_string(chars);
  return "";
}

std::string name_from_path(const std::string& path) {
  std::string stem = path.substr(path.find_last_of('/') + 1);
  stem = stem.substr(0, stem.find('.'));
  return stem.empty() ? "orchid" : stem;
}

}  // namespace orchid

// Style properties: `style` is CSS declarations, "name: value; ...". CSS is ASCII
// case-insensitive in property names and keywords (CSS 2.1 section 4.1.3), so
// "DISPLAY: None" hides as "display:none" does.
#include "document/svg_style.h"

namespace orchid {
namespace {

char lower(char c) { return c >= 'A' && c <= 'Z' ? static_cast<char>(c - 'A' + 'a') : c; }

bool same_ignoring_case(std::string_view a, std::string_view b) {
  if (a.size() != b.size()) return false;
  for (std::size_t i = 0; i < a.size(); ++i)
    if (lower(a[i]) != lower(b[i])) return false;
  return true;
}

// A keyword value in lower case; nullopt stays nullopt.
std::optional<std::string> keyword(std::optional<std::string> value) {
  if (value)
    for (char& c : *value) c = lower(c);
  return value;
}

std::string_view trim(std::string_view s) {
  const char* space = " \t\r\n";
  const std::size_t b = s.find_first_not_of(space);
  if (b == std::string_view::npos) return {};
  return s.substr(b, s.find_last_not_of(space) - b + 1);
}

std::string clean(std::string_view value) {
  value = trim(value);
  if (const std::size_t bang = value.find('!'); bang != std::string_view::npos) value = trim(value.substr(0, bang));
  return std::string(value);
}

}  // namespace

std::optional<std::string> svg_property(const SvgElement& e, std::string_view name) {
  if (const XmlAttribute* style = e.attribute("style")) {
    std::string_view rest = style->value;
    std::optional<std::string> found;
    while (!rest.empty()) {
      const std::size_t semi = rest.find(';');
      const std::string_view decl = rest.substr(0, semi);
      rest = semi == std::string_view::npos ? std::string_view{} : rest.substr(semi + 1);
      const std::size_t colon = decl.find(':');
      if (colon != std::string_view::npos && same_ignoring_case(trim(decl.substr(0, colon)), name)) found = clean(decl.substr(colon + 1));
    }
    if (found) return found;  // the last declaration wins, as in CSS
  }
  if (const XmlAttribute* a = e.attribute(name)) return clean(a->value);
  return std::nullopt;
}

bool svg_display_none(const SvgElement& e) {
  return keyword(svg_property(e, "display")) == std::optional<std::string>("none");
}

bool svg_visible(const SvgElement& e, bool parent_visible) {
  const auto v = keyword(svg_property(e, "visibility"));
  if (!v || *v == "inherit") return parent_visible;
  return *v != "hidden" && *v != "collapse";
}

}  // namespace orchid

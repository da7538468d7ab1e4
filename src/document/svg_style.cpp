// Style properties: `style` is CSS declarations, "name: value; ...".
#include "document/svg_style.h"

namespace orchid {
namespace {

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
      if (colon != std::string_view::npos && trim(decl.substr(0, colon)) == name) found = clean(decl.substr(colon + 1));
    }
    if (found) return found;  // the last declaration wins, as in CSS
  }
  if (const XmlAttribute* a = e.attribute(name)) return clean(a->value);
  return std::nullopt;
}

bool svg_display_none(const SvgElement& e) { return svg_property(e, "display") == std::optional<std::string>("none"); }

bool svg_visible(const SvgElement& e, bool parent_visible) {
  const auto v = svg_property(e, "visibility");
  if (!v || *v == "inherit") return parent_visible;
  return *v != "hidden" && *v != "collapse";
}

}  // namespace orchid

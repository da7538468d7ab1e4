// The start-tag scanner (XML 1.0 section 3.1: Attribute ::= Name Eq AttValue, values in
// ' or " quotes, references by section 4.1).
#include "document/xml_attributes.h"

#include <algorithm>
#include <cstdint>
#include <string_view>
#include <unordered_set>

namespace orchid {
namespace {

bool is_space(char c) { return c == ' ' || c == '\t' || c == '\n' || c == '\r'; }

void append_utf8(std::string& out, std::uint32_t cp) {
  if (cp < 0x80) {
    out += static_cast<char>(cp);
  } else if (cp < 0x800) {
    out += static_cast<char>(0xC0 | (cp >> 6));
    out += static_cast<char>(0x80 | (cp & 0x3F));
  } else if (cp < 0x10000) {
    out += static_cast<char>(0xE0 | (cp >> 12));
    out += static_cast<char>(0x80 | ((cp >> 6) & 0x3F));
    out += static_cast<char>(0x80 | (cp & 0x3F));
  } else {
    out += static_cast<char>(0xF0 | (cp >> 18));
    out += static_cast<char>(0x80 | ((cp >> 12) & 0x3F));
    out += static_cast<char>(0x80 | ((cp >> 6) & 0x3F));
    out += static_cast<char>(0x80 | (cp & 0x3F));
  }
}

}  // namespace

std::string xml_reference_text(std::string_view ref) {
  if (ref == "lt") return "<";
  if (ref == "gt") return ">";
  if (ref == "amp") return "&";
  if (ref == "quot") return "\"";
  if (ref == "apos") return "'";
  if (ref.size() < 2 || ref[0] != '#') return "";
  const bool hex = ref[1] == 'x';
  std::uint32_t cp = 0;
  const std::string_view digits = ref.substr(hex ? 2 : 1);
  if (digits.empty() || digits.size() > 8) return "";
  for (char c : digits) {
    int d = -1;
    if (c >= '0' && c <= '9') d = c - '0';
    else if (hex && c >= 'a' && c <= 'f') d = c - 'a' + 10;
    else if (hex && c >= 'A' && c <= 'F') d = c - 'A' + 10;
    if (d < 0) return "";
    cp = cp * (hex ? 16 : 10) + static_cast<std::uint32_t>(d);
  }
  if (cp == 0 || cp > 0x10FFFF || (cp >= 0xD800 && cp <= 0xDFFF)) return "";
  std::string out;
  append_utf8(out, cp);
  return out;
}

namespace {

// The value between offsets [begin, end) of `text`, decoded, into `a`.
void decode_value(std::string_view text, std::size_t begin, std::size_t end, XmlAttribute& a) {
  a.value_offset = begin;
  const std::string_view raw = text.substr(begin, end - begin);
  if (raw.find('&') == std::string_view::npos) {
    a.value = std::string(raw);
    return;
  }
  for (std::size_t i = 0; i < raw.size();) {
    const std::size_t semi = raw[i] == '&' ? reference_end(raw, i, raw.size()) : std::string_view::npos;
    const std::string decoded = semi != std::string_view::npos ? xml_reference_text(raw.substr(i + 1, semi - i - 1)) : "";
    if (decoded.empty()) {
      a.value += raw[i];
      a.raw_offsets.push_back(begin + i);
      ++i;
      continue;
    }
    for (char c : decoded) {
      a.value += c;
      a.raw_offsets.push_back(begin + i);
    }
    i = semi + 1;
  }
}

}  // namespace

std::size_t reference_end(std::string_view text, std::size_t amp, std::size_t end) {
  const std::size_t semi = text.substr(0, std::min(end, text.size())).substr(amp, 12).find(';');
  return semi == std::string_view::npos ? semi : amp + semi;
}

std::size_t XmlAttribute::file_offset(std::size_t i) const {
  if (raw_offsets.empty()) return value_offset + i;
  return i < raw_offsets.size() ? raw_offsets[i] : raw_offsets.back() + 1;
}

std::vector<XmlAttribute> scan_start_tag(std::string_view text, std::size_t name_offset) {
  std::vector<XmlAttribute> out;
  std::size_t i = name_offset;
  const std::size_t n = text.size();
  while (i < n && !is_space(text[i]) && text[i] != '>' && text[i] != '/') ++i;  // the element's name
  for (;;) {
    while (i < n && is_space(text[i])) ++i;
    if (i >= n || text[i] == '>' || text[i] == '/') return out;
    XmlAttribute a;
    const std::size_t name_begin = i;
    while (i < n && !is_space(text[i]) && text[i] != '=' && text[i] != '>' && text[i] != '/') ++i;
    a.name = std::string(text.substr(name_begin, i - name_begin));
    a.name_offset = name_begin;
    while (i < n && is_space(text[i])) ++i;
    if (i >= n || text[i] != '=') return out;  // not well formed: pugixml would have refused it
    ++i;
    while (i < n && is_space(text[i])) ++i;
    if (i >= n || (text[i] != '"' && text[i] != '\'')) return out;
    const char quote = text[i++];
    const std::size_t close = text.find(quote, i);
    if (close == std::string_view::npos) return out;
    decode_value(text, i, close, a);
    out.push_back(std::move(a));
    i = close + 1;
  }
}

const XmlAttribute* repeated_attribute(const std::vector<XmlAttribute>& attributes) {
  if (attributes.size() < 2) return nullptr;
  std::unordered_set<std::string_view> seen;
  seen.reserve(attributes.size());
  for (const XmlAttribute& a : attributes)
    if (!seen.insert(a.name).second) return &a;
  return nullptr;
}

}  // namespace orchid

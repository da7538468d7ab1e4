// Strict UTF-8 decoding (RFC 3629): the length a lead byte announces, the continuation
// bytes it needs, and the ranges each length may encode.
#include "base/utf8.h"

namespace orchid {
namespace {

bool is_continuation(unsigned char b) { return (b & 0xC0) == 0x80; }

}  // namespace

Utf8Char utf8_char_at(std::string_view text, std::size_t at) {
  const auto lead = static_cast<unsigned char>(text[at]);
  Utf8Char invalid{lead, 1, false};
  if (lead < 0x80) return {lead, 1, true};
  std::size_t size = 0;
  char32_t cp = 0, min = 0;
  if ((lead & 0xE0) == 0xC0)
    size = 2, cp = lead & 0x1F, min = 0x80;
  else if ((lead & 0xF0) == 0xE0)
    size = 3, cp = lead & 0x0F, min = 0x800;
  else if ((lead & 0xF8) == 0xF0)
    size = 4, cp = lead & 0x07, min = 0x10000;
  else
    return invalid;  // a continuation byte, or 0xF8 and above
  if (text.size() - at < size) return invalid;
  for (std::size_t i = 1; i < size; ++i) {
    const auto b = static_cast<unsigned char>(text[at + i]);
    if (!is_continuation(b)) return invalid;
    cp = (cp << 6) | (b & 0x3F);
  }
  if (cp < min || cp > 0x10FFFF || (cp >= 0xD800 && cp <= 0xDFFF)) return invalid;
  return {cp, size, true};
}

std::size_t utf8_length(std::string_view text) {
  std::size_t n = 0;
  for (std::size_t i = 0; i < text.size(); i += utf8_char_at(text, i).size) ++n;
  return n;
}

std::optional<std::size_t> utf8_first_invalid(std::string_view text) {
  for (std::size_t i = 0; i < text.size();) {
    const Utf8Char c = utf8_char_at(text, i);
    if (!c.valid) return i;
    i += c.size;
  }
  return std::nullopt;
}

}  // namespace orchid

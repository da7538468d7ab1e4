// Quoting echoed input: one character at a time, each either kept or escaped, up to the
// number of characters a message may echo.
#include "base/quote.h"

#include <cstdio>

#include "base/utf8.h"

namespace orchid {
namespace {

// Valid characters that are invisible yet act on a terminal (C1 controls such as CSI,
// U+009B) or on the order text is shown in (the "Trojan source" controls).
bool acts_unseen(char32_t cp) {
  return (cp >= 0x80 && cp <= 0x9F) || cp == 0x061C || cp == 0x200E || cp == 0x200F || (cp >= 0x2028 && cp <= 0x202E) ||
         (cp >= 0x2066 && cp <= 0x2069) || cp == 0xFEFF;
}

void append_hex(std::string& out, const char* form, unsigned value) {
  char buf[16];
  std::snprintf(buf, sizeof buf, form, value);
  out += buf;
}

// Up to `max_chars` characters of `text` appended to `out`, escaped; `quote` (0 for
// none) and the backslash escaped too when `quote` is given. The bytes of `text` used.
std::size_t append_escaped(std::string& out, std::string_view text, char quote, std::size_t max_chars) {
  std::size_t i = 0;
  for (std::size_t chars = 0; i < text.size() && chars < max_chars; ++chars) {
    const Utf8Char c = utf8_char_at(text, i);
    const auto byte = static_cast<unsigned char>(text[i]);
    if (!c.valid || c.code_point < 0x20 || c.code_point == 0x7F || (quote && byte == static_cast<unsigned char>(quote)))
      append_hex(out, "\\x%02x", byte);
    else if (quote && byte == '\\')
      out += "\\\\";
    else if (acts_unseen(c.code_point))
      append_hex(out, "\\u%04x", static_cast<unsigned>(c.code_point));
    else
      out.append(text.substr(i, c.size));
    i += c.size;
  }
  return i;
}

std::string cut_note(std::string_view text) { return "... (" + std::to_string(text.size()) + " bytes)"; }

}  // namespace

std::string quoted_input(std::string_view text, char quote, std::size_t max_chars) {
  std::string out(1, quote);
  const std::size_t used = append_escaped(out, text, quote, max_chars);
  out += quote;
  if (used < text.size()) out += cut_note(text);
  return out;
}

std::string printable(std::string_view text, std::size_t max_chars) {
  std::string out;
  const std::size_t used = append_escaped(out, text, 0, max_chars);
  if (used < text.size()) out += cut_note(text);
  return out;
}

}  // namespace orchid

// Reading UTF-8 one character at a time, strictly (RFC 3629 section 4): no overlong
// forms, no surrogates, nothing past U+10FFFF. A byte that starts no valid sequence is
// a character of its own, invalid, so that text of any bytes can be walked and counted.
#pragma once

#include <cstddef>
#include <optional>
#include <string_view>

namespace orchid {

struct Utf8Char {
  char32_t code_point = 0;  // the byte's value when the character is invalid
  std::size_t size = 1;     // bytes, 1 to 4
  bool valid = false;
};

// The character that starts at byte `at` of `text` (`at` < text.size()).
Utf8Char utf8_char_at(std::string_view text, std::size_t at);

// The number of characters of `text`, each invalid byte counted as one.
std::size_t utf8_length(std::string_view text);

// The byte offset of the first byte of `text` that is not valid UTF-8, if there is one.
std::optional<std::size_t> utf8_first_invalid(std::string_view text);

}  // namespace orchid

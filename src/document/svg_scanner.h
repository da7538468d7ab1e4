// The lexer shared by the SVG attribute parsers (path data, transform lists, lengths and
// number lists): white space, comma separators, numbers and arc flags as the grammars of
// SVG 1.1 sections 8.3.9 (path data BNF), 7.6 (transform lists) and 4.2 (basic data
// types) write them. Numbers may follow one another with no separator where the grammar
// can tell them apart: "-1-2" is -1 then -2, ".5.5" is 0.5 then 0.5, and an arc's flags
// are one character each ("0110" is flags 0 and 1, then 10). A number whose value is not
// finite (1e999) is an error, not infinity.
#pragma once

#include <cstddef>
#include <string>
#include <string_view>

#include "document/svg_syntax.h"

namespace orchid {

class SvgScanner {
 public:
  explicit SvgScanner(std::string_view text) : text_(text) {}

  std::size_t offset() const { return pos_; }
  bool at_end() const { return pos_ >= text_.size(); }
  // The byte at the cursor ('\0' at the end).
  char peek() const { return at_end() ? '\0' : text_[pos_]; }
  void advance() { ++pos_; }
  std::string_view text() const { return text_; }

  // wsp*: space, tab, CR, LF (SVG 1.1 section 8.3.9's wsp).
  void skip_space();
  // comma-wsp?: wsp* then at most one comma and wsp*. True when a comma was skipped.
  bool skip_separator();
  // Whether a number starts at the cursor: a sign, a digit, or '.' then a digit.
  bool at_number() const;

  // The character at the cursor (a whole UTF-8 sequence), quoted for a message.
  std::string quoted_char() const;

  // Reads a number at the cursor (no white space is skipped). false with `error` set when
  // no number starts here or its value is not finite; the cursor then stays put.
  bool number(double& value, SvgSyntaxError& error);
  // Reads an arc flag, the single character '0' or '1'.
  bool flag(bool& value, SvgSyntaxError& error);

 private:
  std::string_view text_;
  std::size_t pos_ = 0;
};

// Sets `error` at `offset` and returns false, so that a parser can `return fail(...)`.
bool svg_fail(SvgSyntaxError& error, std::size_t offset, std::string message);

}  // namespace orchid

// The number lexer of SVG 1.1 section 8.3.9 ("number: sign? integer-constant |
// sign? floating-point-constant", with "fractional-constant: digit-sequence? '.'
// digit-sequence | digit-sequence '.'" and "exponent: ('e' | 'E') sign? digit-sequence").
// The value is converted by std::from_chars, which is exact and ignores the locale.
#include "document/svg_scanner.h"

#include <charconv>
#include <cmath>
#include <string>
#include <system_error>
#include <utility>

#include "base/quote.h"
#include "base/utf8.h"

namespace orchid {

namespace {

bool is_digit(char c) { return c >= '0' && c <= '9'; }
bool is_space(char c) { return c == ' ' || c == '\t' || c == '\r' || c == '\n'; }

// The decimal exponent a number's lexeme stands for, roughly (the position of its first
// significant digit): tells an overflow (1e999) from an underflow (1e-999) when
// from_chars reports either as out of range. Clamped so that no digit count overflows.
long decimal_magnitude(std::string_view digits) {
  long before_point = 0, leading_zeros = 0;
  bool seen_point = false, significant = false;
  std::size_t i = 0;
  for (; i < digits.size() && digits[i] != 'e' && digits[i] != 'E'; ++i) {
    const char c = digits[i];
    if (c == '.') {
      seen_point = true;
    } else if (!significant && c == '0') {
      if (seen_point) ++leading_zeros;
    } else {
      significant = true;
      if (!seen_point && before_point < 1000000) ++before_point;
    }
  }
  long exponent = 0, sign = 1;
  if (i < digits.size()) ++i;
  if (i < digits.size() && (digits[i] == '-' || digits[i] == '+')) sign = digits[i++] == '-' ? -1 : 1;
  for (; i < digits.size(); ++i) exponent = std::min(exponent * 10 + (digits[i] - '0'), 100000000L);
  return (before_point > 0 ? before_point : -leading_zeros) + sign * exponent;
}

}  // namespace

bool svg_fail(SvgSyntaxError& error, std::size_t offset, std::string message) {
  error.offset = offset;
  error.message = std::move(message);
  return false;
}

void SvgScanner::skip_space() {
  while (!at_end() && is_space(text_[pos_])) ++pos_;
}

bool SvgScanner::skip_separator() {
  skip_space();
  if (peek() != ',') return false;
  ++pos_;
  skip_space();
  return true;
}

std::string SvgScanner::quoted_char() const {
  if (at_end()) return "the end";
  return quoted_input(text_.substr(pos_, utf8_char_at(text_, pos_).size));
}

bool SvgScanner::at_number() const {
  std::size_t i = pos_;
  if (i < text_.size() && (text_[i] == '+' || text_[i] == '-')) ++i;
  if (i < text_.size() && is_digit(text_[i])) return true;
  return i + 1 < text_.size() && text_[i] == '.' && is_digit(text_[i + 1]);
}

bool SvgScanner::number(double& value, SvgSyntaxError& error) {
  if (!at_number()) {
    return svg_fail(error, pos_, "expected a number, found " + quoted_char());
  }
  const std::size_t start = pos_;
  std::size_t i = pos_;
  const bool negative = text_[i] == '-';
  if (text_[i] == '+' || text_[i] == '-') ++i;
  const std::size_t digits = i;
  while (i < text_.size() && is_digit(text_[i])) ++i;
  if (i < text_.size() && text_[i] == '.') {
    ++i;
    while (i < text_.size() && is_digit(text_[i])) ++i;
  }
  // An exponent only when digits follow: "1em" is 1 then the unit em.
  if (i < text_.size() && (text_[i] == 'e' || text_[i] == 'E')) {
    std::size_t j = i + 1;
    if (j < text_.size() && (text_[j] == '+' || text_[j] == '-')) ++j;
    if (j < text_.size() && is_digit(text_[j])) {
      i = j;
      while (i < text_.size() && is_digit(text_[i])) ++i;
    }
  }
  const std::string_view lexeme = text_.substr(digits, i - digits);
  double magnitude = 0;
  const auto [end, ec] = std::from_chars(lexeme.data(), lexeme.data() + lexeme.size(), magnitude);
  // from_chars calls an underflow (1e-999) out of range too: that one is as near zero as
  // a double can tell, and only an overflow is refused.
  const bool out_of_range = ec == std::errc::result_out_of_range;
  if (out_of_range && decimal_magnitude(lexeme) <= 0) {
    magnitude = 0;
  } else if (out_of_range || ec != std::errc{} || end != lexeme.data() + lexeme.size() || !std::isfinite(magnitude)) {
    return svg_fail(error, start, "a number is too large (" + printable(text_.substr(start, i - start), 32) + ")");
  }
  value = negative ? -magnitude : magnitude;
  pos_ = i;
  return true;
}

bool SvgScanner::flag(bool& value, SvgSyntaxError& error) {
  const char c = peek();
  if (c != '0' && c != '1') return svg_fail(error, pos_, "arc flag must be 0 or 1");
  value = c == '1';
  ++pos_;
  return true;
}

}  // namespace orchid

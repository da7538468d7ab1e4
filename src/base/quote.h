// Input text echoed in a message, made safe to print and short: ids, keys, colours,
// kinds, names and option values come from files and command lines of any origin, so
// what a message repeats of them is quoted and cut (DESIGN.md section 5).
#pragma once

#include <cstddef>
#include <string>
#include <string_view>

namespace orchid {

// At most this many characters of an input are echoed.
inline constexpr std::size_t kQuotedChars = 64;
// A file name is echoed whole up to PATH_MAX, so that the user sees which file it is.
inline constexpr std::size_t kQuotedPathChars = 4096;

// `text` between two `quote` characters ('\'' or '"'), escaped so that no byte of it can
// act on a terminal: control characters (U+0000-U+001F, DEL), bytes that are not valid
// UTF-8, the quote character and the backslash become \xNN (the backslash \\), and the
// invisible characters that act on a terminal or on the reading order (C1 controls,
// U+2028, U+2029, bidirectional controls, U+FEFF) become \uNNNN. Other valid UTF-8 is
// kept. Past `max_chars` characters (a character is a UTF-8 sequence or an invalid
// byte, never split) the text is cut and the quote is followed by "... (N bytes)",
// the whole text's length: 'abc'... (1048576 bytes). The result is at most
// 6 * max_chars + 40 bytes long, whatever `text` is. (Not named `quoted`: for a
// std::string argument, argument-dependent lookup would pick std::quoted of <iomanip>.)
std::string quoted_input(std::string_view text, char quote = '\'', std::size_t max_chars = kQuotedChars);

// A whole message (or a file name) as it may be printed: escaped as quoted_input does
// but for the quote and the backslash, which are kept (a message holds quoted_input's
// escapes already), and cut past `max_chars` characters with "... (N bytes)". The
// last guard of format_problem, for text that reached a message unquoted.
inline constexpr std::size_t kMessageChars = 4096;
std::string printable(std::string_view text, std::size_t max_chars = kMessageChars);

}  // namespace orchid

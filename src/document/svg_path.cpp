// SVG 1.1 path data (section 8.3): the grammar of section 8.3.9, read command by
// command into the flattener. Section 8.3.2: a command's letter may be left out when it
// repeats, and a moveto's extra coordinate pairs are linetos; lower case is relative to
// the current point. Section 8.3.3: a command after Z starts its subpath at the closed
// subpath's first point. Sections 8.3.6 and 8.3.7: S and T reflect the previous curve's
// last control point about the current point, when that curve was of their kind.
#include "document/svg_path.h"

#include <array>
#include <cctype>
#include <string>

#include "document/svg_flatten.h"
#include "document/svg_scanner.h"

namespace orchid {

namespace {

// How many numbers a command takes; -1 for a byte that is not a command.
int argument_count(char command) {
  switch (std::toupper(static_cast<unsigned char>(command))) {
    case 'M': case 'L': case 'T': return 2;
    case 'H': case 'V': return 1;
    case 'C': return 6;
    case 'S': case 'Q': return 4;
    case 'A': return 7;
    case 'Z': return 0;
    default: return -1;
  }
}

struct PathState {
  Vec2 current, start;
  Vec2 last_cubic, last_quad;  // the previous C/S's second control point, Q/T's control point
  char previous = 0;           // the previous command, upper case
  bool closed = false;         // the last command was Z: the next one restarts at `start`
};

// Reads one argument group of `command` (the group starts at `group_offset`) into `n`.
bool read_group(SvgScanner& in, char command, std::size_t group_offset, int count, std::array<double, 7>& n,
                SvgSyntaxError& error) {
  const bool arc = command == 'A' || command == 'a';
  for (int k = 0; k < count; ++k) {
    if (k > 0) in.skip_separator();
    if (arc && (k == 3 || k == 4)) {
      if (in.at_end() || std::isalpha(static_cast<unsigned char>(in.peek())))
        return svg_fail(error, group_offset, "'" + std::string(1, command) + "' needs 7 numbers, found " +
                                                   std::to_string(k));
      bool flag = false;
      if (!in.flag(flag, error)) return false;
      n[k] = flag ? 1 : 0;
      continue;
    }
    if (!in.at_number()) {
      const std::string needs = "'" + std::string(1, command) + "' needs " + std::to_string(count) +
                                (count == 1 ? " number, found " : " numbers, found ") + std::to_string(k);
      if (in.at_end() || argument_count(in.peek()) >= 0) return svg_fail(error, group_offset, needs);
      // Neither a number nor the next command (NaN, --5): say what stands there, at it.
      return svg_fail(error, in.offset(), needs + ", then " + in.quoted_char() + ", which does not start a number");
    }
    if (!in.number(n[k], error)) return false;
  }
  return true;
}

// Applies one argument group of `command` (after any implicit repetition) to the path.
bool apply_group(char command, const std::array<double, 7>& n, std::size_t offset, PathState& s, SvgFlattener& f) {
  const char upper = static_cast<char>(std::toupper(static_cast<unsigned char>(command)));
  const Vec2 base = command == upper ? Vec2{} : s.current;
  if (upper == 'M') {
    s.current = s.start = base + Vec2{n[0], n[1]};
    s.previous = 'M';
    s.closed = false;
    return f.move_to(s.current, offset);
  }
  if (s.closed && !f.move_to(s.start, offset)) return false;
  s.closed = false;
  const Vec2 from = s.current;
  bool ok = true;
  switch (upper) {
    case 'L': s.current = base + Vec2{n[0], n[1]}; ok = f.line_to(s.current, offset); break;
    case 'H': s.current = {base.x + n[0], from.y}; ok = f.line_to(s.current, offset); break;
    case 'V': s.current = {from.x, base.y + n[0]}; ok = f.line_to(s.current, offset); break;
    case 'C':
    case 'S': {
      const bool reflect = upper == 'S';
      const Vec2 c1 = reflect ? (s.previous == 'C' || s.previous == 'S' ? from * 2 - s.last_cubic : from)
                              : base + Vec2{n[0], n[1]};
      const double* rest = reflect ? &n[0] : &n[2];
      s.last_cubic = base + Vec2{rest[0], rest[1]};
      s.current = base + Vec2{rest[2], rest[3]};
      ok = f.cubic_to(from, c1, s.last_cubic, s.current, offset);
      break;
    }
    case 'Q':
    case 'T': {
      const bool reflect = upper == 'T';
      s.last_quad = reflect ? (s.previous == 'Q' || s.previous == 'T' ? from * 2 - s.last_quad : from)
                            : base + Vec2{n[0], n[1]};
      s.current = base + (reflect ? Vec2{n[0], n[1]} : Vec2{n[2], n[3]});
      ok = f.quad_to(from, s.last_quad, s.current, offset);
      break;
    }
    case 'A':
      s.current = base + Vec2{n[5], n[6]};
      ok = f.arc_to({from, s.current, n[0], n[1], n[2], n[3] != 0, n[4] != 0}, offset);
      break;
  }
  s.previous = upper;
  return ok;
}

// Z: back to the subpath's first point (section 8.3.3).
void close_subpath(PathState& s, SvgFlattener& f) {
  f.close();
  s.current = s.start;
  s.previous = 'Z';
  s.closed = true;
}

std::string not_a_command(SvgScanner& in) {
  if (in.at_number()) return "expected a path command before the number";
  const char c = in.peek();
  if (c == '.' || c == '+' || c == '-') return in.quoted_char() + " does not start a number";
  return "path command " + in.quoted_char() + " is not an SVG command";
}

}  // namespace

bool flatten_svg_path(std::string_view d, const Affine& to_canvas, const SvgFlattenOptions& options,
                      std::vector<SvgSubpath>& out, SvgSyntaxError& error) {
  out.clear();
  SvgScanner in(d);
  SvgFlattener f(to_canvas, options, out, error);
  PathState s;
  std::array<double, 7> n{};
  in.skip_space();
  while (!in.at_end()) {
    const std::size_t command_offset = in.offset();
    char command = in.peek();
    const int count = argument_count(command);
    if (count < 0) return svg_fail(error, command_offset, not_a_command(in));
    if (s.previous == 0 && command != 'M' && command != 'm')
      return svg_fail(error, command_offset, "path data must begin with 'M' or 'm', not " + in.quoted_char());
    in.advance();
    in.skip_space();
    if (count == 0) {
      close_subpath(s, f);
      if (in.at_number()) return svg_fail(error, in.offset(), "'" + std::string(1, command) + "' takes no numbers");
      continue;
    }
    // Each group after the first is an implicit command (section 8.3.2), placed at its
    // first number; after a moveto, a lineto.
    std::size_t offset = command_offset;
    char implied = command;
    for (;;) {
      if (!read_group(in, command, offset, count, n, error)) return false;
      if (!apply_group(implied, n, offset, s, f)) return false;
      in.skip_separator();
      if (!in.at_number()) break;
      offset = in.offset();
      if (implied == 'M') implied = 'L';
      if (implied == 'm') implied = 'l';
    }
  }
  return f.finish();
}

}  // namespace orchid

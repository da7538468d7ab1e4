// JSON numbers, strings and points, formatted one fixed way.
#include "convert/json_format.h"

#include <charconv>
#include <cstdio>

namespace orchid {

std::string json_number(double x) {
  char buf[32];
  const auto end = std::to_chars(buf, buf + sizeof buf, x).ptr;
  return std::string(buf, end);
}

std::string json_string(std::string_view s) {
  std::string out = "\"";
  for (char c : s) {
    if (c == '"' || c == '\\') {
      out += '\\';
      out += c;
    } else if (static_cast<unsigned char>(c) < 0x20) {
      char buf[8];
      std::snprintf(buf, sizeof buf, "\\u%04x", static_cast<unsigned>(c));
      out += buf;
    } else {
      out += c;
    }
  }
  return out + "\"";
}

std::string json_point(Vec2 p) { return "[" + json_number(p.x) + ", " + json_number(p.y) + "]"; }

std::string json_points(const std::vector<Vec2>& points) {
  std::string out = "[";
  for (std::size_t i = 0; i < points.size(); ++i) out += (i ? ", " : "") + json_point(points[i]);
  return out + "]";
}

}  // namespace orchid

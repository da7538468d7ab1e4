// The schema `orchidc schema` prints: schema.json, embedded at build time (CMake writes
// schema_text.inc from it), with each "@NAME@" replaced by the reader's own limit from
// document/format_limits.h and read_limits.h. The limits have one source, the C++
// constants the reader uses, so the schema cannot state another number (DESIGN.md
// section 4); schema.json stays valid JSON, its placeholders being strings.
#include "document/schema.h"

#include <cstdio>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

#include "document/format_limits.h"
#include "document/read_limits.h"

namespace orchid {
namespace {

std::string_view schema_template() {
  static constexpr char text[] = {
#include "schema_text.inc"
      0};
  return {text, sizeof text - 1};
}

std::string number(double x) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.17g", x);
  return buf;
}

// Each placeholder of schema.json and the number it stands for.
std::vector<std::pair<std::string, std::string>> placeholders() {
  using namespace format;
  const ReadLimits read;
  return {
      {"MAX_NAME_CHARS", number(kMaxNameChars)},
      {"MAX_ID_CHARS", number(kMaxIdChars)},
      {"MAX_ARRANGE_SEPAL_CHARS", number(kMaxArrangeSepalChars)},
      {"MAX_ARRANGE_PETAL_CHARS", number(kMaxArrangePetalChars)},
      {"MAX_LAYER", number(kMaxLayer)},
      {"MAX_RIPPLE_COUNT", number(kMaxRippleCount)},
      {"MIN_LABELLUM_DEPTH", number(kMinLabellumDepth)},
      {"MAX_LABELLUM_DEPTH", number(kMaxLabellumDepth)},
      {"MIN_TURN_DEGREES", number(-kMaxTurnDegrees)},
      {"MAX_TURN_DEGREES", number(kMaxTurnDegrees)},
      {"MAX_ARRANGE_DEGREES", number(kMaxArrangeDegrees)},
      {"MIN_THREE_STROKE_POINTS", number(kMinThreeStrokePoints)},
      {"MIN_PROFILE_POINTS", number(kMinProfilePoints)},
      {"MIN_OUTLINE_POINTS", number(kMinOutlinePoints)},
      {"MAX_OUTLINE_STROKES", number(kMaxOutlineStrokes)},
      {"OUTLINE_JOIN_PERCENT", number(kOutlineJoinFraction * 100)},
      {"MIN_MODIFIER_POINTS", number(kMinModifierPoints)},
      {"MIN_CREASE_LINE_POINTS", number(kMinCreaseLinePoints)},
      {"MAX_CREASE_LINE_POINTS", number(kMaxCreaseLinePoints)},
      {"ACROSS_MIN_X", number(kAcrossMinX)},
      {"ACROSS_MAX_X", number(kAcrossMaxX)},
      {"ALONG_MIN_T", number(kAlongMinT)},
      {"ALONG_MAX_T", number(kAlongMaxT)},
      {"MAX_COMPONENTS", number(static_cast<double>(read.max_components))},
      {"MAX_STROKE_POINTS", number(static_cast<double>(read.max_stroke_points))},
      {"MAX_OPERATIONS", number(static_cast<double>(read.max_operations))},
  };
}

// The template with every placeholder filled: "@NAME@" (a JSON string standing for a
// number) becomes the number, and @NAME@ inside a string (a pattern) its digits.
std::string fill(std::string_view text) {
  const auto table = placeholders();
  std::string out;
  out.reserve(text.size());
  for (std::size_t i = 0; i < text.size();) {
    const std::size_t at = text.find('@', i);
    if (at == std::string_view::npos) {
      out.append(text.substr(i));
      break;
    }
    const std::size_t end = text.find('@', at + 1);
    const std::string name(text.substr(at + 1, end == std::string_view::npos ? 0 : end - at - 1));
    const std::string* value = nullptr;
    for (const auto& [n, v] : table)
      if (n == name) value = &v;
    if (!value) throw std::logic_error("schema.json has an unknown placeholder @" + name + "@");
    const bool whole_string = at > 0 && text[at - 1] == '"' && end + 1 < text.size() && text[end + 1] == '"';
    out.append(text.substr(i, at - i - (whole_string ? 1 : 0)));
    out += *value;
    i = end + 1 + (whole_string ? 1 : 0);
  }
  return out;
}

}  // namespace

std::string_view json_schema() {
  static const std::string text = fill(schema_template());
  return text;
}

}  // namespace orchid

// The pieces of JSON text orchidc's writers put together, each formatted one fixed way
// (DESIGN.md section 4, determinism): numbers in their shortest form that reads back
// as the same double, strings escaped as JSON requires.
#pragma once

#include <string>
#include <string_view>
#include <vector>

#include "geometry/vec.h"

namespace orchid {

// The shortest decimal that reads back as `x` (std::to_chars): "30", "-0.5", "1e-07".
// `x` must be finite.
std::string json_number(double x);
// `s` as a JSON string, quotes included: '"' and '\\' escaped, control characters as
// \u00XX; other text (UTF-8) as it is.
std::string json_string(std::string_view s);
// [x, y].
std::string json_point(Vec2 p);
// [[x, y], [x, y], ...].
std::string json_points(const std::vector<Vec2>& points);

}  // namespace orchid

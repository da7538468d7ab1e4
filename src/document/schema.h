// The JSON Schema (draft 2020-12) of the "orchid/1" document and the "orchid-ops/1"
// operations file, as `orchidc schema` prints it.
#pragma once

#include <string_view>

namespace orchid {

std::string_view json_schema();

}  // namespace orchid

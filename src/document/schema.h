// The JSON Schema (draft 2020-12) of the "orchid/1" document and the "orchid-ops/1"
// operations file, as `orchidc schema` prints it, with the limits of the reader
// (document/format_limits.h, read_limits.h) in place of schema.json's placeholders.
#pragma once

#include <string_view>

namespace orchid {

std::string_view json_schema();

}  // namespace orchid

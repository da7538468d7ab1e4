#include "document/schema.h"

namespace orchid {

// schema.json, embedded at build time (CMake writes schema_text.inc from it).
std::string_view json_schema() {
  static constexpr char text[] = {
#include "schema_text.inc"
      0};
  return {text, sizeof text - 1};
}

}  // namespace orchid

// The rule for a document's "name" (DESIGN.md section 3), which names the glTF root node:
// 1 to format::kMaxNameChars characters, counted in code points as JSON Schema counts
// them, of valid UTF-8 with no control character (U+0000 to U+001F, DEL) nor U+FFFE or
// U+FFFF, which XML cannot hold (the name is written into SVG by convert).
#pragma once

#include <string>
#include <string_view>

namespace orchid {

// What is wrong with `name`, with the byte it is at, or "" when nothing is.
std::string document_name_problem(std::string_view name);

// The name of a document that gives none: its file's stem ("dir/mitten.json" -> "mitten"),
// or "orchid".
std::string name_from_path(const std::string& path);

}  // namespace orchid

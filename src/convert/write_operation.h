// Operations written back as orchid/1 JSON (DESIGN.md section 3), the inverse of
// document/read_operation.h: the same kinds and keys, each operation one line.
#pragma once

#include <string>
#include <vector>

#include "document/operation.h"

namespace orchid {

// One operation, {"fold": {"component": ..., ...}}: every field it carries, the
// optional ones (a fold's arc, rigidity and law) only where they are not the default.
std::string operation_json(const Operation& op);

// A JSON array of operations, one a line, each line after the first starting with
// `indent` (the array's closing bracket too).
std::string operations_json(const std::vector<Operation>& ops, const std::string& indent);

}  // namespace orchid

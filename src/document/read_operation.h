// Reading the operations of a document or an operations file (DESIGN.md section 3):
// folds and creases, which shape a part's flat layout, and rotates, mirrors and
// arranges, which pose parts about the head.
#pragma once

#include <cstddef>
#include <optional>
#include <vector>

#include "document/field_reader.h"
#include "document/json_tree.h"
#include "document/operation.h"

namespace orchid {

// Reads `v`, the operation at `index` of "operations": an object of one key, "fold",
// "crease", "rotate", "mirror" or "arrange". Its problems are in the component it
// names; nullopt if there was any.
std::optional<Operation> read_operation(FieldReader& r, const JsonValue& v, std::size_t index);

// The "operations" array: every operation that reads well, in order.
std::vector<Operation> read_operations(FieldReader& r, const JsonValue& v);

}  // namespace orchid

// An orchid/1 document written as JSON (DESIGN.md section 3), the inverse of
// document/read_document.h: `orchidc convert` writes it, and reading it back gives an
// equal Document (the same strokes, fields and operations, every number the same
// double). Deterministic: fixed key order, numbers in their shortest exact form.
#pragma once

#include <string>
#include <vector>

#include "document/document.h"

namespace orchid {

// The whole document, one component per line or two, one operation per line, ending
// in a newline. Every field a component carries is written; those at their default
// (layer by kind, snap true, depth 1, no ripple, no detail) are left out.
std::string write_document_json(const Document& doc);

// A three-stroke part's "modifiers" value, [{"across": t, "curve": [...]}, {"along": [...]}].
std::string modifiers_json(const std::vector<Modifier>& modifiers);

// An operations file, {"format": "orchid-ops/1", "operations": [...]}, on one line.
std::string write_ops_json(const std::vector<Operation>& ops);

}  // namespace orchid

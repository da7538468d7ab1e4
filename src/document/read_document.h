// Reading orchid documents (DESIGN.md section 3) from JSON or SVG, with every rule checked and
// every problem placed at its file, line and column.
#pragma once

#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "document/document.h"
#include "document/load_source.h"
#include "document/json_tree.h"
#include "document/read_limits.h"
#include "base/problems.h"

namespace orchid {

// Parses and validates an "orchid/1" document, or an SVG drawing (read_svg.h) when the
// text is XML (its first byte but white space and a BOM is '<'). Collects every problem it can find
// (not just the first) and returns nullopt if there was any.
std::optional<Document> read_document(const SourceFile& source, Problems& problems, ReadLimits limits = {});

// load_source and read_document.
std::optional<Document> read_document_file(const std::string& path, Problems& problems, ReadLimits limits = {});

// An operations file, {"format": "orchid-ops/1", "operations": [...]} (the --ops of the
// commands). Its operations run after the document's, in the order given.
std::optional<std::vector<Operation>> read_ops_file(const std::string& path, Problems& problems,
                                                    ReadLimits limits = {});

// The operations of an "orchid-ops/1" JSON tree, parsed from `placed_in` (the file
// itself, or the SVG whose <metadata> holds the JSON). The operations remember
// `placed_in` for later messages.
std::optional<std::vector<Operation>> read_ops_tree(const JsonValue& root, std::shared_ptr<const SourceFile> placed_in,
                                                    Problems& problems, ReadLimits limits = {});

}  // namespace orchid

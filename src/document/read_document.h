// Reading orchid documents (DESIGN.md section 3) from JSON, with every rule checked and
// every problem placed at its file, line and column.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "document/document.h"
#include "document/load_source.h"
#include "document/read_limits.h"
#include "base/problems.h"

namespace orchid {

// Parses and validates an "orchid/1" document. Collects every problem it can find
// (not just the first) and returns nullopt if there was any.
std::optional<Document> read_document(const SourceFile& source, Problems& problems, ReadLimits limits = {});

// load_source and read_document.
std::optional<Document> read_document_file(const std::string& path, Problems& problems, ReadLimits limits = {});

// An operations file, {"format": "orchid-ops/1", "operations": [...]} (the --ops of the
// commands). Its operations run after the document's, in the order given.
std::optional<std::vector<Operation>> read_ops_file(const std::string& path, Problems& problems,
                                                    ReadLimits limits = {});

}  // namespace orchid

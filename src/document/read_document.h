// Reading orchid documents (DESIGN.md section 3) from JSON, with every rule checked and
// every problem placed at its file, line and column.
#pragma once

#include <cstddef>
#include <optional>
#include <string>

#include "document/document.h"
#include "base/problems.h"

namespace orchid {

struct ReadLimits {
  std::size_t max_file_bytes = 64u << 20;
  std::size_t max_components = 256;
  std::size_t max_stroke_points = 2'000'000;
};

// Loads a whole file. A missing or unreadable file is a CannotOpen problem, a read that
// fails part way an Io problem, a file over `max_bytes` a BadInput problem.
std::optional<SourceFile> load_source(const std::string& path, std::size_t max_bytes, Problems& problems);

// Parses and validates an "orchid/1" document. Collects every problem it can find
// (not just the first) and returns nullopt if there was any.
std::optional<Document> read_document(const SourceFile& source, Problems& problems, ReadLimits limits = {});

// load_source and read_document.
std::optional<Document> read_document_file(const std::string& path, Problems& problems, ReadLimits limits = {});

// An operations file, {"format": "orchid-ops/1", "operations": [...]} (the --ops of the
// commands). Its operations run after the document's, in the order given.
std::optional<std::vector<Operation>> read_ops_file(const std::string& path, Problems& problems, ReadLimits limits = {});

}  // namespace orchid

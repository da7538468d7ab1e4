// Loading an input file whole into memory, as a SourceFile that can place problems.
#pragma once

#include <cstddef>
#include <optional>
#include <string>

#include "base/problems.h"

namespace orchid {

// Loads a whole file through read_input_file (base/input_file.h): a missing, unreadable
// or not regular file (a FIFO, a folder) is a CannotOpen problem, a read that
// fails part way an Io problem, a file over `max_bytes` a BadInput problem.
std::optional<SourceFile> load_source(const std::string& path, std::size_t max_bytes, Problems& problems);

}  // namespace orchid

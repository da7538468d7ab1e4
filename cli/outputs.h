// The outputs a command names: their formats by extension, and putting them in place
// together (export/output_file.h stages each) once every one is ready.
#pragma once

#include <string>

#include "export/output_file.h"

namespace orchid::cli {

bool ends_with(const std::string& s, const char* suffix);

// Renames the staged outputs into place, then writes `to_stdout` (for an output "-").
// Returns the exit code: 0, or that of what went wrong, with the problems printed.
int finish_outputs(OutputSet& files, const std::string& to_stdout, Problems& problems, const char* command);

}  // namespace orchid::cli

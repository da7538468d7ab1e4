// The outputs a command names: their formats by extension, and putting them in place
// together (export/output_file.h stages each) once every one is ready.
#pragma once

#include <string>

#include "export/output_file.h"

namespace orchid::cli {

// Whether `path` ends in `extension` (".svg"), in any case: "DRAWING.SVG" is an SVG, as
// the file managers of Windows and macOS, whose names ignore case, save it.
bool has_extension(const std::string& path, const char* extension);

// Renames the staged outputs into place, then writes `to_stdout` (for an output "-").
// Returns the exit code: 0, or that of what went wrong, with the problems printed.
int finish_outputs(OutputSet& files, const std::string& to_stdout, Problems& problems, const char* command);

}  // namespace orchid::cli

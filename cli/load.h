// The steps the commands share: read the document and its operations files, build the
// flower, render it, and put the outputs in place.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "export/output_file.h"
#include "export/pov_writer.h"
#include "flower/flower.h"

namespace orchid::cli {

bool ends_with(const std::string& s, const char* suffix);

// The document, then each --ops file's operations after its own, in the order given.
// `fold_stretch`: work out what each fold stretches (only the analysis shows it).
std::optional<Flower> load_flower(const std::string& path, const std::vector<std::string>& ops_files,
                                  Problems& problems, bool fold_stretch = false);

// Renames the staged outputs into place, then writes `to_stdout` (for an output "-").
// Returns the exit code: 0, or that of what went wrong, with the problems printed.
int finish_outputs(OutputSet& files, const std::string& to_stdout, Problems& problems, const char* command);

// Renders `scene` (written for `pov`) with POV-Ray and prints POV-Ray's warnings;
// nullopt on failure, with the problems saying why.
std::optional<std::string> render_png(const std::string& scene, const PovOptions& pov, double timeout_seconds,
                                      Problems& problems);

}  // namespace orchid::cli

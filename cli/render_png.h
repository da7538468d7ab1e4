// A PNG of the flower: its POV-Ray scene rendered, and POV-Ray's warnings printed.
#pragma once

#include <optional>
#include <string>

#include "base/problems.h"
#include "export/pov_writer.h"

namespace orchid::cli {

// Renders `scene` (written for `pov`) with POV-Ray and prints POV-Ray's warnings;
// nullopt on failure, with the problems saying why.
std::optional<std::string> render_png(const std::string& scene, const PovOptions& pov, double timeout_seconds,
                                      Problems& problems);

}  // namespace orchid::cli

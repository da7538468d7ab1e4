// Running POV-Ray 3.7 as a child process: an argument vector (no shell), -D (no
// display), in a temporary folder that is removed afterwards, with a timeout.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "base/problems.h"
#include "scene/quality.h"

namespace orchid {

struct RenderOptions {
  int width = 800, height = 600;
  Quality quality = Quality::Final;
  double timeout_seconds = 600;
};

struct RenderResult {
  std::optional<std::string> png;     // the image, metadata stripped; nullopt if the render failed
  std::vector<std::string> warnings;  // POV-Ray's parse warnings and other "Warning:" lines, even on failure
  double seconds = 0;                 // wall time of the POV-Ray run
};

// The POV-Ray program, as an absolute path: $ORCHID_POVRAY if set, else "povray" found
// on $PATH; nullopt if that names no executable program.
std::optional<std::string> find_povray();

// Renders `scene` to PNG. A missing POV-Ray is a MissingTool problem; a failed or
// timed-out render a ToolFailed problem carrying the lines of POV-Ray's log that say why.
// On any problem the result has no png.
RenderResult render_pov(const std::string& scene, const RenderOptions& options, Problems& problems);

}  // namespace orchid

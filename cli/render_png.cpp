#include "render_png.h"

#include <cstdio>

#include "base/quote.h"
#include "render/povray.h"

namespace orchid::cli {

std::optional<std::string> render_png(const std::string& scene, const PovOptions& pov, double timeout_seconds,
                                      Problems& problems) {
  RenderOptions render;
  render.width = pov.width, render.height = pov.height, render.quality = pov.quality;
  render.timeout_seconds = timeout_seconds;
  const RenderResult r = render_pov(scene, render, problems);
  for (const std::string& w : r.warnings) std::fprintf(stderr, "orchidc: warning: POV-Ray: %s\n", printable(w).c_str());
  return r.png;
}

}  // namespace orchid::cli

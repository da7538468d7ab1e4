// The stages the commands share: read the document, build the flower, render it.
#pragma once

#include <cstdio>
#include <optional>
#include <string>

#include "document/read_document.h"
#include "export/pov_writer.h"
#include "flower/flower.h"
#include "render/povray.h"

namespace orchid::cli {

inline std::optional<Flower> load_flower(const std::string& path, Problems& problems) {
  auto doc = read_document_file(path, problems);
  if (!doc) return std::nullopt;
  return build_flower(*doc, problems);
}

// Renders `scene` (written for `pov`) with POV-Ray and prints POV-Ray's warnings;
// empty on failure, with the problems saying why.
inline std::string render_png(const std::string& scene, const PovOptions& pov, double timeout_seconds,
                              Problems& problems) {
  RenderOptions render;
  render.width = pov.width, render.height = pov.height, render.quality = pov.quality;
  render.timeout_seconds = timeout_seconds;
  const RenderResult r = render_pov(scene, render, problems);
  for (const std::string& w : r.warnings) std::fprintf(stderr, "orchidc: warning: POV-Ray: %s\n", w.c_str());
  return r.png;
}

}  // namespace orchid::cli

// How carefully a scene is lit and rendered, shared by the POV-Ray scene writer, the
// renderer and the command line.
#pragma once

#include <optional>
#include <string>

namespace orchid {

enum class Quality {
  Draft,  // point lights, hard shadows, no anti-aliasing
  Final,  // an area light for soft shadows, anti-aliased on one POV-Ray thread
};

const char* quality_name(Quality quality);

// "draft" or "final"; nullopt for anything else.
std::optional<Quality> parse_quality(const std::string& text);

}  // namespace orchid

// POV-Ray 3.7 scenes (DESIGN.md section 4; the orchid paper renders with POV-Ray,
// section 4): self-contained, assumed_gamma 1.0, a camera and lights that frame the
// flower, one mesh2 per part with normals and uv, and the part's texture.
#pragma once

#include <optional>
#include <string>

#include "flower/flower.h"
#include "render/camera.h"

namespace orchid {

enum class Quality {
  Draft,  // point lights, hard shadows
  Final,  // an area light for soft shadows
};
const char* quality_name(Quality quality);
// "draft" or "final"; nullopt for anything else.
std::optional<Quality> parse_quality(const std::string& text);

struct PovOptions {
  View view = View::ThreeQuarter;
  int width = 800, height = 600;  // only the aspect ratio matters to the scene
  Quality quality = Quality::Final;
  // A bare scene: the same camera and meshes, one light, plain pigments and no
  // double illumination; benchmarks compare against it to price the lighting.
  bool bare = false;
};

// The whole scene as text. No #include, no #version-dependent features that warn, and
// identifiers made from part ids by keeping [A-Za-z0-9_] (POV-Ray allows 40 characters:
// each is "P<index>_" and at most 30 of the id's). Numbers are written with %.7g, so the
// same flower always gives the same bytes.
std::string write_pov(const Flower& flower, const PovOptions& options);

// The identifier a part gets in the scene.
std::string pov_identifier(const std::string& id, std::size_t index);

}  // namespace orchid

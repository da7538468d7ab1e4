// The fold analysis as data ("orchid-analysis/1", DESIGN.md section 4) and as a picture:
// the outline, triangles coloured by class with the pruned ones faded, fold axes drawn
// and numbered, foldable areas outlined.
#pragma once

#include <string>

#include "flower/flower.h"

namespace orchid {

// In document units and canvas coordinates (the sketch as drawn, before snap or pose).
// Numbers are rounded to 1e-6 of a unit, so the same flower always gives the same bytes.
std::string write_analysis_json(const Flower& flower);

// An SVG of every analysed part where it was drawn, y up as on the canvas.
std::string write_analysis_svg(const Flower& flower);

}  // namespace orchid

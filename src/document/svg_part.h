// A component as the SVG walk gathers it (svg_walk.h), before its strokes are given
// their roles and checked (svg_component.h): the element that makes it, its kind, its
// Inkscape layer and its strokes.
#pragma once

#include <cstddef>
#include <optional>
#include <string>
#include <vector>

#include "document/component.h"
#include "document/svg_shapes.h"

namespace orchid {

// data-orchid-stroke (DESIGN.md section 3); None when the stroke does not say.
enum class SvgStrokeRole { None, Axis, Left, Right, Outline, Profile };

struct SvgPartStroke {
  SvgStrokeRole role = SvgStrokeRole::None;
  SvgStroke stroke;
  std::size_t element = 0;  // the shape it was drawn by
};

struct SvgPart {
  std::size_t element = 0;  // the group (or lone shape) that is the component
  ComponentKind kind = ComponentKind::Cutout;
  bool kind_given = false;
  bool broken = false;      // a problem was found inside it: it is not assembled  // by data-orchid-kind (or a lone shape): no strokes is then an error
  std::optional<int> layer;  // its Inkscape layer's onion-skin index
  std::size_t layer_element = 0;
  std::vector<SvgPartStroke> strokes;
};

}  // namespace orchid

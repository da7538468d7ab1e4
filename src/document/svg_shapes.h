// The strokes of SVG 1.1's basic shapes and paths (sections 8 and 9): path, polyline,
// polygon, line, rect (with rounded corners), circle and ellipse, each flattened through
// its element's transform into canvas coordinates, one stroke per subpath.
#pragma once

#include <cstddef>
#include <string>
#include <string_view>
#include <vector>

#include "document/affine.h"
#include "document/svg_path.h"
#include "document/svg_report.h"
#include "document/svg_tree.h"
#include "document/units.h"
#include "geometry/vec.h"

namespace orchid {

// One stroke as drawn: a flattened subpath (svg_path.h) whose offsets are in the file
// (of what made each point) rather than in its attribute, and which is closed by Z, by a
// shape that is closed, or by ending where it began (the closing point not repeated).
using SvgStroke = SvgSubpath;

// What flattening may spend: the points of one stroke (ReadLimits::max_stroke_points),
// and what is left of the drawing's (ReadLimits::max_drawing_points), which each shape
// draws down.
struct SvgShapeBudget {
  Units units = Units::Millimetres;  // for the canvas coordinates' range
  double tolerance = 0.01;           // canvas units
  std::size_t per_stroke = 0;
  std::size_t remaining = 0;
};

// Whether `name` (an element's local name) is a shape the reader takes strokes from.
bool is_svg_shape(std::string_view name);

// Appends the strokes of the shape `e` (local name `name`) to `out`, its user space
// mapped to the canvas by `ctm`. false with problems at their places (a bad path at its
// command, a negative radius at its attribute, a point too far for the canvas).
// A shape that SVG does not render (a rect of no width, a path with no d) has none.
bool svg_shape_strokes(const SvgElement& e, std::string_view name, const Affine& ctm, SvgShapeBudget& budget,
                       const SvgReport& report, const std::string& component, std::vector<SvgStroke>& out);

}  // namespace orchid

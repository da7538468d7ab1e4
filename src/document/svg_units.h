// The units of an SVG drawing (DESIGN.md section 3, issue 12): the document's units, the
// map from the root's user space to the canvas, the head, and the flattening tolerance,
// from the root's width, height, viewBox, preserveAspectRatio and data-orchid-units /
// data-orchid-head.
//
// Document units: data-orchid-units ("mm", "cm", "m", "px") if given, else the unit of
// the root's width (or height): mm, cm and px (or none) as they are, in, pt and pc as mm.
// A width in the document's own unit is its number (exact: a px page is not turned into
// mm and back).
// The canvas point of a user-space point (x, y) is (sx x, -sy y): y turned to point up,
// the user-space origin kept as the canvas origin (what `orchidc convert` writes back),
// sx and sy the document units per user unit. With a viewBox they are the viewport's
// width and height over the viewBox's; preserveAspectRatio's meet (the default) takes
// the smaller, slice the larger, none each its own (its alignment would only move the
// drawing, and the origin stays). Without a viewBox a user unit is a px.
#pragma once

#include <optional>

#include "document/affine.h"
#include "document/svg_report.h"
#include "document/svg_tree.h"
#include "document/units.h"
#include "geometry/vec.h"

namespace orchid {

// Curves are flattened until no chord strays more than this from its curve: a hundredth
// of a millimetre, in whatever units the document has.
inline constexpr double kSvgFlatteningMm = 0.01;

struct SvgCanvas {
  Units units = Units::Pixels;
  Affine to_canvas;        // the root's user space to the canvas (document units, y up)
  Vec2 head{0, 0};         // data-orchid-head, or the viewBox's centre on the canvas
  double tolerance = 0;    // kSvgFlatteningMm in document units
};

// Document units per millimetre.
double units_per_mm(Units units);

// The canvas of the drawing whose root is `root`; nullopt with problems at the root's
// attributes (a zero or negative viewBox, a width that is not a length, ...).
std::optional<SvgCanvas> read_svg_canvas(const SvgElement& root, const SvgReport& report);

}  // namespace orchid

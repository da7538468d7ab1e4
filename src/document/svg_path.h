// SVG 1.1 path data (section 8.3): every command, absolute and relative (M L H V C S Q
// T A Z), arcs by appendix F.6, flattened adaptively into polylines in canvas units.
#pragma once

#include <cstddef>
#include <string_view>
#include <vector>

#include "document/affine.h"
#include "document/svg_syntax.h"
#include "geometry/vec.h"

namespace orchid {

// One subpath, flattened: its points in canvas units (after `to_canvas`), whether it was
// closed by Z (the closing point is not repeated), and for each point the offset within
// the attribute value of the command that produced it.
struct SvgSubpath {
  std::vector<Vec2> points;
  std::vector<std::size_t> offsets;
  bool closed = false;
};

struct SvgFlattenOptions {
  // The most a chord may stray from its curve, in canvas units (both ways: no point of the
  // curve is farther from the polyline, no point of the polyline farther from the curve).
  // Raised where a double cannot hold it: to 1e-8 of a curve's size and 1e-9 of its
  // distance from the canvas origin.
  double tolerance = 0.01;
  std::size_t max_points = 0;   // over all subpaths; 0 = no limit. Past it: an error, not a cut
};

// Parses and flattens `d` through `to_canvas`. false with `error` set on the first
// syntax error, non-finite number or budget overrun; `out` is then unspecified.
bool flatten_svg_path(std::string_view d, const Affine& to_canvas, const SvgFlattenOptions& options,
                      std::vector<SvgSubpath>& out, SvgSyntaxError& error);

}  // namespace orchid

// Stroke preprocessing for outlines, sculpture paper section 6.3: what the user drew
// becomes a ring a sheet of paper could be cut along, or a reason it cannot.
#pragma once

#include <cstddef>
#include <string>
#include <variant>
#include <vector>

#include "geometry/vec.h"

namespace orchid {

struct PreparedOutline {
  std::vector<Vec2> ring;  // counter-clockwise, simple, about `spacing` apart
  bool reversed = false;   // the input was clockwise
  double spacing = 0;      // effective_spacing of the request
};

// Why an outline cannot be a sheet of paper. Points are indices into the input.
struct OutlineProblem {
  enum class Kind { TooFewPoints, ZeroArea, SelfCrossing } kind;
  std::size_t point = 0;        // the input point the message is about
  std::size_t other_point = 0;  // SelfCrossing: the first point of the other edge
  Vec2 where;                   // SelfCrossing: where the edges meet
  std::string message;
};

// Removes repeated points, refuses fewer than three distinct points or a zero area,
// smooths a dense stroke (preprocess/smooth_stroke.h), refuses a self-crossing of what
// results (numbered as the input), orients the ring counter-clockwise, simplifies it with
// Douglas-Peucker (tolerance spacing / 10 or sqrt(area) / 200 if that is smaller,
// halved while the simplification would make the ring cross itself) and resamples it to equal spacing (corners kept), using
// effective_spacing(input, spacing). `spacing` must be positive and finite.
std::variant<PreparedOutline, OutlineProblem> prepare_outline(const std::vector<Vec2>& input, double spacing);

// The outline's perimeter with a tablet's jitter smoothed away (smooth_stroke at the
// scale of the spacing default_spacing would give the stroke as drawn): the length the
// user meant, which jitter can inflate several times. perimeter(input) for a stroke
// drawn with few points.
double drawn_perimeter(const std::vector<Vec2>& input);

// A default spacing for an outline, measured on the stroke smoothed as drawn_perimeter
// smooths it: its perimeter over 96 (the analysis example of
// DESIGN.md shows a 96-point outline), or a twelfth of the square root of its area if
// that is finer, so that a jagged outline with a long perimeter keeps its shape.
double default_spacing(const std::vector<Vec2>& input);

// The spacing actually used for a requested one: at most a 32nd of drawn_perimeter,
// so that a detail as coarse as the outline itself cannot flatten it.
double effective_spacing(const std::vector<Vec2>& input, double requested);

}  // namespace orchid

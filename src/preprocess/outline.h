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
  std::vector<Vec2> ring;  // counter-clockwise, simple, spacing apart
  bool reversed = false;   // the input was clockwise
  double spacing = 0;
};

// Why an outline cannot be a sheet of paper. Points are indices into the input.
struct OutlineProblem {
  enum class Kind { TooFewPoints, ZeroArea, SelfCrossing } kind;
  std::size_t point = 0;        // the input point the message is about
  std::size_t other_point = 0;  // SelfCrossing: the first point of the other edge
  Vec2 where;                   // SelfCrossing: where the edges meet
  std::string message;
};

// Removes repeated points, refuses fewer than three distinct points, a zero area or a
// self-crossing, orients the ring counter-clockwise, simplifies it with
// Douglas-Peucker (tolerance spacing / 10, halved while the simplification would make
// the ring cross itself) and resamples it to equal spacing (corners kept), at most a
// sixteenth of the perimeter apart so that a coarse spacing cannot flatten the ring.
// `spacing` must be positive and finite.
std::variant<PreparedOutline, OutlineProblem> prepare_outline(const std::vector<Vec2>& input, double spacing);

// A default spacing for an outline: its perimeter over 96, as the analysis example of
// DESIGN.md shows a 96-point outline.
double default_spacing(const std::vector<Vec2>& input);

}  // namespace orchid

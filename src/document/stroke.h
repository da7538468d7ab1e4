// A stroke as drawn on the canvas (document units, x right, y up).
#pragma once

#include <cstddef>
#include <vector>

#include "geometry/vec.h"

namespace orchid {

// The points of a stroke, with the byte offset of each point in the source, for messages.
struct Stroke {
  std::vector<Vec2> points;
  std::vector<std::size_t> point_offsets;
  std::size_t offset = 0;  // of the stroke's array
};

}  // namespace orchid

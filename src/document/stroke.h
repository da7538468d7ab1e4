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
  // An outline joined from several strokes (document/join_outline.h): each point's
  // stroke and its number in that stroke as drawn, both from 0, so that a message can
  // name the point the user drew; empty for a stroke drawn as one.
  std::vector<std::size_t> joined_stroke, joined_point;
};

}  // namespace orchid

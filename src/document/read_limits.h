// The limits the readers keep to, so that a hostile or mistaken file costs bounded
// time and memory (DESIGN.md section 5). The numbers are base/budget.h's.
#pragma once

#include <cstddef>

#include "base/budget.h"

namespace orchid {

struct ReadLimits {
  std::size_t max_file_bytes = budget::kFileBytes;
  std::size_t max_components = budget::kComponents;
  std::size_t max_stroke_points = budget::kStrokePoints;  // of one stroke
  std::size_t max_operations = budget::kCommandOperations;  // of one file; the command's are checked again
  std::size_t max_drawing_points = budget::kSvgPoints;      // an SVG's strokes, flattened, all together
};

}  // namespace orchid

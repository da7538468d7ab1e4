// The limits the readers keep to, so that a hostile or mistaken file costs bounded
// time and memory (DESIGN.md section 5).
#pragma once

#include <cstddef>

namespace orchid {

struct ReadLimits {
  std::size_t max_file_bytes = 64u << 20;
  std::size_t max_components = 256;
  std::size_t max_stroke_points = 2'000'000;
};

}  // namespace orchid

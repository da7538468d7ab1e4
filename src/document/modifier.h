// A modifier stroke of a three-stroke part (orchid paper section 3.3, Fig. 2 right): a
// curve that warps the petal or sepal out of its plane.
#pragma once

#include <cstddef>
#include <vector>

#include "geometry/vec.h"

namespace orchid {

struct Modifier {
  enum class Kind {
    Across,  // `curve`: [x, dz] with x from -1 (left edge) to 1 (right edge), at `at` along the axis
    Along,   // `along`: [t, dz] with t from 0 (base) to 1 (tip)
  } kind = Kind::Across;
  double at = 0.5;
  std::vector<Vec2> curve;
  std::size_t offset = 0;
};

}  // namespace orchid

// A colour as the writers want it: linear RGB (glTF, and POV-Ray with assumed_gamma 1).
#pragma once

namespace orchid {

// Linear RGB in [0, 1].
struct Color {
  double r = 1, g = 1, b = 1;
};

}  // namespace orchid

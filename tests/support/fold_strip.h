// A strip of sheet across a fold axis, for the tests of folds and their stretch.
#pragma once

#include <vector>

#include "document/fold_law.h"
#include "geometry/mesh.h"
#include "geometry/vec.h"
#include "sculpt/fold.h"

namespace orchid::test {

// A strip across the axis x = 0: points at x = -2 .. 10, the moving side x > 0.
struct Strip {
  std::vector<Vec2> flat;           // n columns of two points, y = 0 and 1
  std::vector<char> moving;
  std::vector<Vec3> positions;      // flat at z = 0
  std::vector<Triangle> triangles;  // two between neighbouring columns, counter-clockwise
};

Strip strip(int n = 1201);

// A fold about the y axis by `degrees`, its moving side +x.
FoldSpec about_y_axis(double degrees, FoldLaw law = FoldLaw::Linear);

}  // namespace orchid::test

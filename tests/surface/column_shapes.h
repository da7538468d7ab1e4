// Outlines the column's tests share.
#pragma once

#include <vector>

#include "geometry/vec.h"
#include "shapes.h"

namespace orchid::test {

struct Shape {
  const char* name;
  std::vector<Vec2> outline;
  double spacing;
};

// DESIGN.md section 3's column, a disc, a strip with right-angled corners, a wavy ring
// and a dumbbell (two lobes and a neck: junctions in its analysis).
inline std::vector<Shape> shapes() {
  return {{"design_column", {{-2, 0}, {2, 0}, {2.5, 4}, {0, 7}, {-2.5, 4}}, 0.25},
          {"disc", circle(200, 6), 0.4},
          {"strip", rectangle(15, 3), 0.3},
          {"wavy", wavy(400, 8, 0.3, 5), 0.5},
          {"dumbbell", dumbbell(0.2), 0.6}};
}

}  // namespace orchid::test

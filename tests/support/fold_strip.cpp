// The fold tests' strip and axis.
#include "fold_strip.h"

#include <cmath>
#include <cstdint>

namespace orchid::test {

Strip strip(int n) {
  Strip s;
  for (int i = 0; i < n; ++i) {
    const double x = -2 + 12.0 * i / (n - 1);
    for (double y : {0.0, 1.0}) {
      s.flat.push_back({x, y});
      s.moving.push_back(x > 0);
      s.positions.push_back({x, y, 0});
    }
    if (i + 1 < n) {
      const auto a = static_cast<std::uint32_t>(2 * i);
      s.triangles.push_back({a, a + 2, a + 3});
      s.triangles.push_back({a, a + 3, a + 1});
    }
  }
  return s;
}

FoldSpec about_y_axis(double degrees, FoldLaw law) {
  FoldSpec f;
  f.origin = {0, 0};
  f.direction = {0, 1};
  f.normal = {1, 0};
  f.angle = degrees * M_PI / 180;
  f.law = law;
  return f;
}

}  // namespace orchid::test

// The edge strokes issue 12 (point 6) measures a petal's fit by: a smooth lens, a
// 10 mm corner, a lobe with a notch and a zigzag of +-2 mm wiggles, each a left edge
// of a petal along the axis from (0, 0) to (0, 40); the right edge is its mirror. Then
// as a person draws them with few points: a lens of 7, shoulders drawn as sharp corners
// (turning 63 degrees, past kStrokeCornerDegrees) and a wave of 4 waves, 6 points each.
#pragma once

#include <cmath>
#include <vector>

#include "geometry/vec.h"

namespace orchid::test {

struct PetalShape {
  const char* name;
  std::vector<Vec2> left;
  double width;  // from the left edge's farthest point to the right's
};

inline const std::vector<Vec2> kPetalAxis{{0, 0}, {0, 40}};

inline std::vector<Vec2> mirrored(std::vector<Vec2> stroke) {
  for (Vec2& p : stroke) p.x = -p.x;
  return stroke;
}

inline std::vector<PetalShape> petal_shapes() {
  std::vector<Vec2> lens, lens7, zigzag{{0, 0}}, wave{{0, 0}};
  for (int k = 0; k <= 64; ++k) lens.push_back({-9 * std::sin(M_PI * k / 64.0), 40 * k / 64.0});
  for (int k = 0; k <= 6; ++k) lens7.push_back({-9 * std::sin(M_PI * k / 6.0), 40 * k / 6.0});
  for (int k = 0; k <= 16; ++k) zigzag.push_back({k % 2 ? -10.0 : -6.0, 4.0 + 2 * k});
  zigzag.push_back({0, 40});
  for (int k = 0; k <= 24; ++k) wave.push_back({-8 - 2 * std::sin(2 * M_PI * k / 6.0), 4.0 + 32.0 * k / 24});
  wave.push_back({0, 40});
  return {{"lens", lens, 18},
          {"corner", {{0, 0}, {-10, 20}, {0, 40}}, 20},
          {"lobed", {{0, 0}, {-6, 4}, {-9, 10}, {-9, 17}, {-4, 20}, {-9, 23}, {-9, 30}, {-6, 36}, {0, 40}}, 18},
          {"zigzag", zigzag, 20},
          {"lens of 7 points", lens7, 18},
          {"shoulders", {{0, 0}, {-10, 5}, {-10, 35}, {0, 40}}, 20},
          {"wave", wave, 20}};
}

}  // namespace orchid::test

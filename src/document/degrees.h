// Sine and cosine of an angle in degrees, exact at multiples of 90 degrees, so that
// rotate(90) and an arc's x-axis-rotation of 90 give 0 and 1, not 6.1e-17.
#pragma once

#include <cmath>

namespace orchid {

struct SinCos {
  double sin = 0, cos = 1;
};

inline SinCos sincos_degrees(double degrees) {
  const double a = std::fmod(degrees, 360.0);
  if (a == 0) return {0, 1};
  if (a == 90 || a == -270) return {1, 0};
  if (a == 180 || a == -180) return {0, -1};
  if (a == 270 || a == -90) return {-1, 0};
  const double r = a * (M_PI / 180);
  return {std::sin(r), std::cos(r)};
}

}  // namespace orchid

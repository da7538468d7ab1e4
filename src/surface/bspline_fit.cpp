// Cubic B-spline interpolation with uniform knots and natural end conditions, the
// classical tridiagonal solve, for the orchid paper's petals (section 3.3): at a knot
// the uniform cubic B-spline is (Q[k-1] + 4 Q[k] + Q[k+1]) / 6, and with the reflected
// end points 2 Q[0] - Q[1] its end is Q[0] with no second derivative.
#include "surface/bspline_fit.h"

#include <algorithm>
#include <stdexcept>

#include "surface/bspline.h"

namespace orchid {

std::vector<Vec2> interpolating_control_points(const std::vector<Vec2>& samples) {
  const std::size_t n = samples.size();
  if (n < 2) throw std::invalid_argument("a B-spline through points needs at least 2");
  std::vector<Vec2> q(samples);
  if (n == 2) return q;
  // Rows 1..n-2: Q[k-1] + 4 Q[k] + Q[k+1] = 6 D[k], with Q[0] and Q[n-1] known. Forward
  // elimination leaves Q[k] + c[k] Q[k+1] = d[k]; back substitution from Q[n-1].
  std::vector<double> c(n, 0);
  std::vector<Vec2> d(n);
  d[0] = samples[0];
  for (std::size_t k = 1; k + 1 < n; ++k) {
    const double pivot = 4 - c[k - 1];  // at least 4 - 1/(2 + sqrt 3) > 3: never small
    c[k] = 1 / pivot;
    d[k] = (samples[k] * 6.0 - d[k - 1]) * (1 / pivot);
  }
  for (std::size_t k = n - 2; k >= 1; --k) q[k] = d[k] - q[k + 1] * c[k];
  return q;
}

Vec2 natural_bspline_point(const std::vector<Vec2>& control, double t) {
  const std::size_t n = control.size();
  if (n < 2) throw std::invalid_argument("a B-spline curve needs at least 2 control points");
  const std::size_t spans = n - 1;
  const double x = std::clamp(t, 0.0, 1.0) * static_cast<double>(spans);
  const std::size_t i = std::min(static_cast<std::size_t>(x), spans - 1);
  // The span's four points of the extended polygon: control[i - 1 .. i + 2], reflected
  // beyond the ends.
  auto extended = [&](std::ptrdiff_t k) -> Vec2 {
    if (k < 0) return control[0] * 2.0 - control[1];
    if (k >= static_cast<std::ptrdiff_t>(n)) return control[n - 1] * 2.0 - control[n - 2];
    return control[static_cast<std::size_t>(k)];
  };
  const auto b = bspline_basis(x - static_cast<double>(i));
  Vec2 p{0, 0};
  for (int j = 0; j < 4; ++j) p = p + extended(static_cast<std::ptrdiff_t>(i) - 1 + j) * b[static_cast<std::size_t>(j)];
  return p;
}

}  // namespace orchid

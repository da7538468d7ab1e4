// A 2D affine map as SVG writes one, matrix(a b c d e f): x' = a x + c y + e,
// y' = b x + d y + f (SVG 1.1 section 7.4). Used for nested transforms and the
// user-space-to-canvas map of an SVG drawing.
#pragma once

#include <cmath>

#include "geometry/vec.h"

namespace orchid {

struct Affine {
  double a = 1, b = 0, c = 0, d = 1, e = 0, f = 0;

  Vec2 apply(Vec2 p) const { return {a * p.x + c * p.y + e, b * p.x + d * p.y + f}; }
  // The linear part only: how a difference vector maps.
  Vec2 apply_vector(Vec2 v) const { return {a * v.x + c * v.y, b * v.x + d * v.y}; }
  // The largest stretch of any direction (the larger singular value). Computed on the
  // entries divided by the largest, so that entries past 1e77 (whose squares' squares
  // overflow) or under 1e-77 give their stretch, not inf or 0; infinite when it is past
  // the doubles.
  double max_scale() const {
    const double m = std::fmax(std::fmax(std::fabs(a), std::fabs(b)), std::fmax(std::fabs(c), std::fabs(d)));
    if (!(m > 0) || !std::isfinite(m)) return m;
    const double p = a / m, q = b / m, r = c / m, s = d / m;
    const double s1 = p * p + q * q + r * r + s * s;
    const double det = p * s - q * r;
    return m * std::sqrt((s1 + std::sqrt(std::fmax(0.0, s1 * s1 - 4 * det * det))) / 2);
  }
  // This map after `inner`: (this * inner)(p) = this(inner(p)).
  friend Affine operator*(const Affine& outer, const Affine& inner) {
    return {outer.a * inner.a + outer.c * inner.b, outer.b * inner.a + outer.d * inner.b,
            outer.a * inner.c + outer.c * inner.d, outer.b * inner.c + outer.d * inner.d,
            outer.a * inner.e + outer.c * inner.f + outer.e, outer.b * inner.e + outer.d * inner.f + outer.f};
  }
};

}  // namespace orchid

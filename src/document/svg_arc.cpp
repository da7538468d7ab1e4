// Endpoint to centre parameterization of an elliptical arc: SVG 1.1 appendix F.6.5
// (steps 1 to 4) with the out-of-range radii correction of F.6.6. Written in ratios
// (x1'/rx, y1'/ry) rather than products (rx^2 ry^2), and their length by hypot rather
// than squared, so that radii from the smallest to the largest finite double neither
// overflow nor lose the chord.
#include "document/svg_arc.h"

#include <cmath>

#include "document/degrees.h"

namespace orchid {

Vec2 SvgArcCentre::at(double t) const {
  const double x = rx * std::cos(t), y = ry * std::sin(t);
  return {centre.x + cos_phi * x - sin_phi * y, centre.y + sin_phi * x + cos_phi * y};
}

std::optional<SvgArcCentre> svg_arc_centre(const SvgArcEndpoints& arc) {
  // F.6.2: identical endpoints omit the arc; a zero radius makes it a line.
  if (arc.from == arc.to) return std::nullopt;
  SvgArcCentre out;
  out.rx = std::fabs(arc.rx);
  out.ry = std::fabs(arc.ry);
  if (out.rx == 0 || out.ry == 0) return std::nullopt;
  const SinCos phi = sincos_degrees(arc.x_axis_degrees);
  out.sin_phi = phi.sin;
  out.cos_phi = phi.cos;
  // F.6.5.1: the midpoint difference in the ellipse's own axes.
  const double hx = (arc.from.x - arc.to.x) / 2, hy = (arc.from.y - arc.to.y) / 2;
  const double x1 = phi.cos * hx + phi.sin * hy, y1 = -phi.sin * hx + phi.cos * hy;
  // F.6.6.2: Lambda = |(x1'/rx, y1'/ry)|^2 > 1 means the radii cannot reach. Its root is
  // taken by hypot, not by squaring: ratios past 1e154 (tiny radii) or under 1e-154 (huge
  // ones) would overflow or vanish squared; a ratio that overflows is still "past 1".
  const double h = std::hypot(x1 / out.rx, y1 / out.ry);
  if (!(h > 0)) return std::nullopt;
  double ux = 0, uy = 0, ccx = 0, ccy = 0;
  if (h > 1) {
    // F.6.6.3 scales the radii by h = sqrt(Lambda): rx h = hypot(x1', y1' rx / ry), which
    // does not overflow where x1'/rx did; the centre is then the chord's midpoint.
    const double rx = out.rx, ry = out.ry;
    out.rx = std::hypot(x1, y1 * (rx / ry));
    out.ry = std::hypot(x1 * (ry / rx), y1);
    ux = x1 / out.rx;
    uy = y1 / out.ry;
  } else {
    // F.6.5.2's centre in the ellipse's axes, cx' = coef rx y1'/ry and cy' = -coef ry x1'/rx
    // with coef = sqrt((1 - Lambda) / Lambda), in unit-circle terms (ccx, ccy) =
    // coef (uy, -ux); coef u is written sqrt(1 - Lambda) (u / h) so that a tiny h (radii
    // that dwarf the chord) gives a unit vector, not an overflow.
    ux = x1 / out.rx;
    uy = y1 / out.ry;
    const double root = std::sqrt((1 - h) * (1 + h)) * (arc.large_arc == arc.sweep ? -1 : 1);
    ccx = root * (uy / h);
    ccy = -root * (ux / h);
  }
  if (!std::isfinite(out.rx) || !std::isfinite(out.ry) || !std::isfinite(ccx) || !std::isfinite(ccy))
    return std::nullopt;
  // F.6.5.3: back to user space, about the chord's midpoint.
  const double cx = out.rx * ccx, cy = out.ry * ccy;
  const double mx = (arc.from.x + arc.to.x) / 2, my = (arc.from.y + arc.to.y) / 2;
  out.centre = {phi.cos * cx - phi.sin * cy + mx, phi.sin * cx + phi.cos * cy + my};
  // F.6.5.5 and F.6.5.6: the start angle and the sweep, on the unit circle.
  const Vec2 u{ux - ccx, uy - ccy}, v{-ux - ccx, -uy - ccy};
  out.theta1 = std::atan2(u.y, u.x);
  double dtheta = std::atan2(cross(u, v), dot(u, v));
  if (!arc.sweep && dtheta > 0) dtheta -= 2 * M_PI;
  if (arc.sweep && dtheta < 0) dtheta += 2 * M_PI;
  out.dtheta = dtheta;
  if (!std::isfinite(out.centre.x) || !std::isfinite(out.centre.y)) return std::nullopt;
  return out;
}

}  // namespace orchid

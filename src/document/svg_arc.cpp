// Endpoint to centre parameterization of an elliptical arc: SVG 1.1 appendix F.6.5
// (steps 1 to 4) with the out-of-range radii correction of F.6.6. Written in ratios
// (x1'/rx, y1'/ry) rather than products (rx^2 ry^2) so that radii up to the largest
// finite double neither overflow nor lose the chord.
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
  // F.6.6.2: Lambda > 1 means the radii cannot reach; F.6.6.3 scales them by sqrt(Lambda).
  double ux = x1 / out.rx, uy = y1 / out.ry;
  const double lambda = ux * ux + uy * uy;
  if (!(lambda > 0) || !std::isfinite(lambda)) return std::nullopt;
  double coef = 0;  // F.6.5.2's square root, in ratios: sqrt((1 - Lambda) / Lambda)
  if (lambda > 1) {
    const double s = std::sqrt(lambda);
    out.rx *= s;
    out.ry *= s;
    ux /= s;
    uy /= s;
  } else {
    coef = std::sqrt((1 - lambda) / lambda);
    if (arc.large_arc == arc.sweep) coef = -coef;
  }
  if (!std::isfinite(out.rx) || !std::isfinite(out.ry) || !std::isfinite(coef)) return std::nullopt;
  // F.6.5.2: the centre in the ellipse's axes, cx' = coef rx y1'/ry, cy' = -coef ry x1'/rx,
  // in unit-circle terms (ccx, ccy) = coef (uy, -ux).
  const double ccx = coef * uy, ccy = -coef * ux;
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

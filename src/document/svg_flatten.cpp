// Adaptive flattening of path segments into canvas polylines.
//
// Béziers are affine-invariant, so a curve is mapped to the canvas by its control points
// and flattened there: de Casteljau subdivision at t = 1/2 until both inner control
// points lie within the tolerance of the chord (the curve lies in the hull of its control
// points, so then it lies within the tolerance of the chord, and the chord of it). A
// quadratic is raised to the cubic it is exactly.
//
// An arc (SVG 1.1 appendix F.6) is flattened in angle steps on the unit circle that
// L = to_canvas * R(phi) * diag(rx, ry) maps onto the canvas ellipse: a chord of angle
// step s strays 1 - cos(s/2) from the unit circle, and L stretches no distance more than
// its larger singular value, so s = 2 acos(1 - tolerance / max_scale(L)) keeps the
// canvas error under the tolerance, whatever the transform's scale, rotation or skew.
//
// Hostile input: the tolerance is raised to at least kRelativeTolerance of the curve's
// own size (a tolerance of 1e-300 on a curve 1e6 across asks for nothing a double can
// hold) and kPrecision of its distance from the origin (at 1e15 a double cannot tell
// points 0.1 apart, and same_point() takes points nearer than kPrecision / 10 of that
// for one, so that every step of a curve is a point the budget counts: no path of
// curves too small for their place costs work without points). Subdivision stops at
// kMaxDepth, and every point is counted against the budget as it is produced, so no
// path hangs or outgrows it.
#include "document/svg_flatten.h"

#include <algorithm>
#include <cmath>
#include <string>

#include "document/svg_scanner.h"  // svg_fail

namespace orchid {

namespace {

// The finest tolerance, relative to a curve's size (its control points' extent, or the
// canvas ellipse's larger semi-axis).
constexpr double kRelativeTolerance = 1e-8;
// The finest tolerance, relative to a curve's distance from the canvas origin.
constexpr double kPrecision = 1e-9;
// At most 2^kMaxDepth chords a Bézier; with the tolerance above, never reached by a
// curve whose hull shrinks as subdivision expects (4 times a level).
constexpr int kMaxDepth = 18;

// The squared distance from p to the segment ab (no square root: it is compared only).
double distance2_to_segment(Vec2 p, Vec2 a, Vec2 b) {
  const Vec2 ab = b - a;
  const double len2 = dot(ab, ab);
  const double t = len2 > 0 ? std::clamp(dot(p - a, ab) / len2, 0.0, 1.0) : 0.0;
  const Vec2 d = p - (a + ab * t);
  return dot(d, d);
}

double magnitude(Vec2 p) { return std::max(std::fabs(p.x), std::fabs(p.y)); }

// Whether two canvas points are one: equal, or apart by no more than rounding leaves
// after a relative path returns to where it began.
bool same_point(Vec2 a, Vec2 b) {
  const double eps = kPrecision / 10 * std::max(1.0, magnitude(a));
  return std::fabs(a.x - b.x) <= eps && std::fabs(a.y - b.y) <= eps;
}

}  // namespace

SvgFlattener::SvgFlattener(const Affine& to_canvas, const SvgFlattenOptions& options,
                           std::vector<SvgSubpath>& out, SvgSyntaxError& error)
    : to_canvas_(to_canvas),
      tolerance_(options.tolerance),
      max_points_(options.max_points),
      out_(out),
      error_(error) {}

void SvgFlattener::forget_lone_moveto() {
  if (!out_.empty() && !drawn_) {
    points_ -= out_.back().points.size();
    out_.pop_back();
  }
}

bool SvgFlattener::add(Vec2 q, std::size_t offset) {
  if (!std::isfinite(q.x) || !std::isfinite(q.y))
    return svg_fail(error_, offset, "the path's coordinates are too large for the canvas");
  SvgSubpath& s = out_.back();
  if (!s.points.empty() && same_point(s.points.back(), q)) return true;
  // One point past the budget may stand for a moment: Z may drop it (it is the first
  // again) or the next moveto may (it is a lone moveto). A second one is past for good.
  if (max_points_ != 0 && points_ > max_points_) return over_budget();
  s.points.push_back(q);
  s.offsets.push_back(offset);
  if (++points_ == max_points_ + 1) overrun_offset_ = offset;
  return true;
}

bool SvgFlattener::over_budget() {
  return svg_fail(error_, overrun_offset_, "the path flattens to more than " + std::to_string(max_points_) + " points");
}

bool SvgFlattener::move_to(Vec2 p, std::size_t offset) {
  forget_lone_moveto();
  out_.emplace_back();
  drawn_ = false;
  return add(to_canvas_.apply(p), offset);
}

bool SvgFlattener::line_to(Vec2 p, std::size_t offset) {
  drawn_ = true;
  return add(to_canvas_.apply(p), offset);
}

bool SvgFlattener::quad_to(Vec2 from, Vec2 c, Vec2 p, std::size_t offset) {
  // The cubic with the same curve: inner control points 2/3 of the way to the quadratic's.
  return cubic_to(from, from + (c - from) * (2.0 / 3), p + (c - p) * (2.0 / 3), p, offset);
}

bool SvgFlattener::cubic_to(Vec2 from, Vec2 c1, Vec2 c2, Vec2 p, std::size_t offset) {
  drawn_ = true;
  const Vec2 q[4] = {to_canvas_.apply(from), to_canvas_.apply(c1), to_canvas_.apply(c2), to_canvas_.apply(p)};
  Box2 box;
  double far = 0;
  for (const Vec2& v : q) {
    box.add(v);
    far = std::max(far, magnitude(v));
  }
  const double size = std::max(box.size().x, box.size().y);
  if (!std::isfinite(size)) return svg_fail(error_, offset, "the path's coordinates are too large for the canvas");
  const double tolerance = std::fmax(tolerance_, std::fmax(kRelativeTolerance * size, kPrecision * far));
  // No point of the curve is farther from its chord than the diagonal of its box.
  if (!(size * M_SQRT2 > tolerance)) return add(q[3], offset);
  // Subdivided about q[0] in units of `size`, so that no squared distance overflows.
  const CubicFrame frame{q[0], size, (tolerance / size) * (tolerance / size), offset};
  const double inv = 1 / size;
  const Vec2 local[4] = {{0, 0}, (q[1] - q[0]) * inv, (q[2] - q[0]) * inv, (q[3] - q[0]) * inv};
  if (!cubic(local, frame, 0)) return false;
  return add(q[3], offset);
}

// Adds the points of cubic `p` (in `frame`'s units) after its first, but for its last.
bool SvgFlattener::cubic(const Vec2 (&p)[4], const CubicFrame& frame, int depth) {
  const bool flat = distance2_to_segment(p[1], p[0], p[3]) <= frame.tolerance2 &&
                    distance2_to_segment(p[2], p[0], p[3]) <= frame.tolerance2;
  if (flat || depth >= kMaxDepth) return true;
  // de Casteljau at t = 1/2.
  const Vec2 p01 = (p[0] + p[1]) * 0.5, p12 = (p[1] + p[2]) * 0.5, p23 = (p[2] + p[3]) * 0.5;
  const Vec2 p012 = (p01 + p12) * 0.5, p123 = (p12 + p23) * 0.5, mid = (p012 + p123) * 0.5;
  const Vec2 left[4] = {p[0], p01, p012, mid}, right[4] = {mid, p123, p23, p[3]};
  return cubic(left, frame, depth + 1) && add(frame.origin + mid * frame.size, frame.offset) &&
         cubic(right, frame, depth + 1);
}

bool SvgFlattener::arc_to(const SvgArcEndpoints& arc, std::size_t offset) {
  if (arc.from == arc.to) return true;  // F.6.2: omitted
  const auto centre = svg_arc_centre(arc);
  if (!centre) return line_to(arc.to, offset);
  drawn_ = true;
  const SvgArcCentre& e = *centre;
  // L: the unit circle onto the canvas ellipse.
  const Affine unit{e.cos_phi * e.rx, e.sin_phi * e.rx, -e.sin_phi * e.ry, e.cos_phi * e.ry, 0, 0};
  const double stretch = (to_canvas_ * unit).max_scale();
  // An ellipse stretched past the doubles has points past them too: refused as they are.
  if (!std::isfinite(stretch)) return svg_fail(error_, offset, "the path's coordinates are too large for the canvas");
  const double far = magnitude(to_canvas_.apply(e.centre)) + stretch;
  const double ratio = std::clamp(std::fmax(tolerance_, kPrecision * far) / stretch, kRelativeTolerance, 2.0);
  const double step = 2 * std::acos(1 - (std::isfinite(ratio) ? ratio : 2.0));
  // At most 2 pi / 2 acos(1 - kRelativeTolerance), about 22 000 chords.
  const double n = std::ceil(std::fabs(e.dtheta) / step);
  const auto count = static_cast<std::size_t>(std::clamp(n, 1.0, 1e6));
  for (std::size_t i = 1; i < count; ++i) {
    const double t = e.theta1 + e.dtheta * (static_cast<double>(i) / static_cast<double>(count));
    if (!add(to_canvas_.apply(e.at(t)), offset)) return false;
  }
  return add(to_canvas_.apply(arc.to), offset);
}

void SvgFlattener::close() {
  if (out_.empty() || !drawn_) return;
  SvgSubpath& s = out_.back();
  s.closed = true;
  if (s.points.size() > 1 && same_point(s.points.front(), s.points.back())) {
    s.points.pop_back();
    s.offsets.pop_back();
    --points_;
  }
}

bool SvgFlattener::finish() {
  forget_lone_moveto();
  return max_points_ == 0 || points_ <= max_points_ || over_budget();
}

}  // namespace orchid

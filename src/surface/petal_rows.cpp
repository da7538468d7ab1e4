// Fitting a petal's strokes (orchid paper section 3.3), each read as the smooth curve
// through its drawn points (surface/stroke_curve.h). Errors are measured at equal
// fractions (a stroke's point against its fitted curve's point at the same fraction of
// the length), which bounds the distance from the stroke to the curve and from the curve
// to the stroke both, so a fit that rings between its samples counts as far off.
#include "surface/petal_rows.h"

#include <algorithm>
#include <array>
#include <cmath>

#include "base/budget.h"
#include "surface/bspline_fit.h"
#include "surface/stroke_curve.h"

namespace orchid {
namespace {

constexpr std::size_t kFirstSpans = 8;
constexpr double kSnapToAxis = 0.01;  // of the axis's chord
constexpr std::size_t kChecksPerSpan = 8;  // fractions between the knots a fit is checked at, besides the stroke's points

struct Stroke {
  explicit Stroke(std::vector<Vec2> points)
      : curve(std::move(points)), fractions(curve.point_fractions()), path_fractions(curve.path_fractions()) {}
  StrokeCurve curve;
  std::vector<double> fractions;       // of its drawn points
  std::vector<double> path_fractions;  // of its flattened curve's points
};

// The control points through the stroke's points at `spans` equal fractions.
std::vector<Vec2> fitted(const Stroke& s, std::size_t spans) {
  std::vector<Vec2> samples;
  samples.reserve(spans + 1);
  for (std::size_t k = 0; k <= spans; ++k) samples.push_back(s.curve.at(static_cast<double>(k) / static_cast<double>(spans)));
  return interpolating_control_points(samples);
}

// The largest distance, at one fraction, of the stroke from the curve of `control`: at
// the stroke's points and kChecksPerSpan fractions a span.
double fit_error(const Stroke& s, const std::vector<Vec2>& control) {
  double worst = 0;
  for (std::size_t i = 0; i < s.fractions.size(); ++i)
    worst = std::max(worst, distance(s.curve.points()[i], natural_bspline_point(control, s.fractions[i])));
  const std::size_t checks = (control.size() - 1) * kChecksPerSpan;
  for (std::size_t k = 1; k < checks; ++k) {
    const double t = static_cast<double>(k) / static_cast<double>(checks);
    worst = std::max(worst, distance(s.curve.at(t), natural_bspline_point(control, t)));
  }
  return worst;
}

// The same of the mesh's row of edges through the curve at `rows` equal steps. The
// stroke's flattened curve (StrokeCurve::path) and the edges are both straight between
// their points, so their distance is largest at one of those: checking them all is exact.
double mesh_error(const Stroke& s, const std::vector<Vec2>& control, std::size_t rows) {
  std::vector<Vec2> vertex(rows + 1);
  for (std::size_t j = 0; j <= rows; ++j) vertex[j] = natural_bspline_point(control, static_cast<double>(j) / static_cast<double>(rows));
  double worst = 0;
  for (std::size_t j = 0; j <= rows; ++j)
    worst = std::max(worst, distance(s.curve.at(static_cast<double>(j) / static_cast<double>(rows)), vertex[j]));
  for (std::size_t i = 0; i < s.path_fractions.size(); ++i) {
    const double x = s.path_fractions[i] * static_cast<double>(rows);
    const std::size_t j = std::min(static_cast<std::size_t>(x), rows - 1);
    const Vec2 on_mesh = lerp(vertex[j], vertex[j + 1], x - static_cast<double>(j));
    worst = std::max(worst, distance(s.curve.path()[i], on_mesh));
  }
  return worst;
}

// The largest distance between the edges at one fraction, over 256 fractions.
double width_of(const Stroke& left, const Stroke& right) {
  double w = 0;
  for (int k = 0; k <= 256; ++k) w = std::max(w, distance(left.curve.at(k / 256.0), right.curve.at(k / 256.0)));
  return w;
}

// The three curves at `spans`, and their largest error.
double fit_all(const std::array<Stroke, 3>& strokes, std::size_t spans, std::array<std::vector<Vec2>, 3>& control) {
  double worst = 0;
  for (std::size_t i = 0; i < 3; ++i) {
    control[i] = fitted(strokes[i], spans);
    worst = std::max(worst, fit_error(strokes[i], control[i]));
  }
  return worst;
}

// The spans the strokes need: the first of 8, 12, 18... within `tolerance`, or, when
// more spans stop bringing the curves nearer (the best of three tries not 10% better
// than the best of the three before: jitter, or detail finer than the budget can follow,
// which interpolation would only chase), the fewest within 25% of the best error seen,
// and at most `most`. Interpolation's error at a corner depends on where
// the samples fall about it as well as on their spacing, so it is judged over tries.
std::size_t needed_spans(const std::array<Stroke, 3>& strokes, double tolerance, std::size_t most) {
  std::array<std::vector<Vec2>, 3> control;
  std::vector<std::pair<std::size_t, double>> tries;  // spans, error
  auto best_of = [&](std::size_t from, std::size_t to) {
    double best = INFINITY;
    for (std::size_t k = from; k < to; ++k) best = std::min(best, tries[k].second);
    return best;
  };
  for (std::size_t spans = std::min(kFirstSpans, most);; spans = std::min(most, spans + spans / 2)) {
    tries.emplace_back(spans, fit_all(strokes, spans, control));
    const std::size_t n = tries.size();
    if (tries.back().second <= tolerance) return spans;
    const bool stalled = n >= 6 && best_of(n - 3, n) > 0.9 * best_of(n - 6, n - 3);
    if (stalled || spans == most) {
      const double best = best_of(0, n);
      for (const auto& [s, error] : tries)
        if (error <= 1.25 * best) return s;
    }
  }
}

}  // namespace

PetalRows fit_petal_rows(const std::vector<Vec2>& axis, const std::vector<Vec2>& left, const std::vector<Vec2>& right,
                         std::size_t min_mesh_rows, std::size_t most_spans) {
  const std::array<Stroke, 3> strokes{Stroke(axis), Stroke(joined_to_axis(left, axis)), Stroke(joined_to_axis(right, axis))};
  PetalRows out;
  out.width = width_of(strokes[1], strokes[2]);
  std::array<std::vector<Vec2>, 3> control;
  const std::size_t spans = needed_spans(strokes, kPetalFitTolerance * out.width, std::clamp<std::size_t>(most_spans, 1, budget::kPetalSpans));
  out.error = fit_all(strokes, spans, control);
  // The mesh within its tolerance, or within the fit's error and the fit's tolerance
  // more where the fit could not come nearer.
  const double mesh_tolerance = std::max(kPetalMeshTolerance * out.width, out.error + kPetalFitTolerance * out.width);
  for (std::size_t rows = std::clamp<std::size_t>(std::max(min_mesh_rows, spans), 1, budget::kPetalMeshRows);;
       rows = std::min(budget::kPetalMeshRows, rows + (rows + 3) / 4)) {
    out.mesh_rows = rows;
    out.mesh_error = 0;
    for (std::size_t i = 0; i < 3; ++i) out.mesh_error = std::max(out.mesh_error, mesh_error(strokes[i], control[i], rows));
    if (out.mesh_error <= mesh_tolerance || rows == budget::kPetalMeshRows) break;
  }
  out.axis = std::move(control[0]);
  out.left = std::move(control[1]);
  out.right = std::move(control[2]);
  return out;
}

std::vector<Vec2> joined_to_axis(std::vector<Vec2> edge, const std::vector<Vec2>& axis) {
  const double scale = std::max(distance(axis.front(), axis.back()), 1e-12);
  // An end drawn within kSnapToAxis of the axis's is meant there: moved onto it, rather
  // than joined by a hairpin a hand did not mean (paphiopedilum's sepal stops 0.2 mm
  // past its axis's tip, 0.5% of the axis).
  if (distance(edge.front(), axis.front()) <= kSnapToAxis * scale) {
    edge.front() = axis.front();
  } else {
    edge.insert(edge.begin(), axis.front());
  }
  if (distance(edge.back(), axis.back()) <= kSnapToAxis * scale) {
    edge.back() = axis.back();
  } else {
    edge.push_back(axis.back());
  }
  return edge;
}

}  // namespace orchid

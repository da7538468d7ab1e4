// Outline preprocessing, sculpture paper section 6.3: equal spacing controls the
// resolution ("lots of small zigzags" otherwise), and line simplification (the
// paper's [17], Douglas-Peucker) removes the runs of collinear points that gave the
// paper's Delaunay code flat triangles.
#include "preprocess/outline.h"

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "cgal/ring_is_simple.h"
#include "geometry/polyline.h"
#include "geometry/ring_crossing.h"
#include "preprocess/smooth_stroke.h"

namespace orchid {
namespace {

std::string format_point(Vec2 p) {
  char buf[96];
  std::snprintf(buf, sizeof buf, "(%.6g, %.6g)", p.x, p.y);  // six digits: a place on the canvas, not a size
  return buf;
}

std::vector<Vec2> pick(const std::vector<Vec2>& ring, const std::vector<std::size_t>& indices) {
  std::vector<Vec2> out;
  out.reserve(indices.size());
  for (std::size_t i : indices) out.push_back(ring[i]);
  return out;
}

// Where `stroke` crosses itself, in the input's numbering: `original` maps the points
// of the ring it was made of to the input's, and stroke.source its edges to that ring's.
OutlineProblem crossing_problem(const SmoothedStroke& stroke, std::size_t ring_size,
                                const std::vector<std::size_t>& original) {
  OutlineProblem problem{OutlineProblem::Kind::SelfCrossing, 0, 0, {}, "the outline touches or crosses itself"};
  const auto c = find_ring_crossing(stroke.ring);
  if (!c) return problem;
  const std::size_t a = stroke.source[c->edge_a], b = stroke.source[c->edge_b];
  problem.point = original[a];
  problem.other_point = original[b];
  problem.where = c->where;
  problem.message = "the outline crosses itself at " + format_point(c->where) + ": the edge from point " +
                    std::to_string(original[a]) + " to point " + std::to_string(original[(a + 1) % ring_size]) +
                    " meets the edge from point " + std::to_string(original[b]) + " to point " +
                    std::to_string(original[(b + 1) % ring_size]) + " (points count from 0)";
  return problem;
}

// The spacing of default_spacing, measured on `ring` as it is.
double spacing_of(const std::vector<Vec2>& ring) {
  const double by_perimeter = perimeter(ring) / 96.0;
  const double by_area = std::sqrt(std::fabs(signed_area(ring))) / 12.0;
  return by_area > 0 ? std::min(by_perimeter, by_area) : by_perimeter;
}

// Douglas-Peucker at a tolerance that removes jitter finer than the spacing but never
// more than a small fraction of the shape's size, so a coarse spacing does not shave off
// area. Simplification can also pull a narrow neck shut; halve the tolerance until it
// does not. The indices of the points kept.
std::vector<std::size_t> simplify(const std::vector<Vec2>& ring, double spacing, double area) {
  for (double tolerance = std::min(spacing / 10, std::sqrt(std::fabs(area)) / 200);; tolerance /= 2) {
    std::vector<std::size_t> kept = douglas_peucker_ring(ring, tolerance);
    if (tolerance < spacing * 1e-6) {
      kept.resize(ring.size());
      for (std::size_t i = 0; i < ring.size(); ++i) kept[i] = i;
    }
    if (kept.size() >= 3 && ring_is_simple(pick(ring, kept))) return kept;
  }
}

// Where the corners (increasing indices into a ring) are among the points `kept` of it;
// a corner Douglas-Peucker dropped (a turn within its tolerance) is none.
std::vector<std::size_t> kept_corners(const std::vector<std::size_t>& corners, const std::vector<std::size_t>& kept) {
  std::vector<std::size_t> out;
  for (std::size_t c : corners) {
    auto at = std::lower_bound(kept.begin(), kept.end(), c);
    if (at != kept.end() && *at == c) out.push_back(static_cast<std::size_t>(at - kept.begin()));
  }
  return out;
}

struct DrawnMeasures {
  double perimeter = 0, spacing = 0;
};

// The stroke smoothed as drawn_perimeter and default_spacing say, measured. A part asks
// for both several times over (its spacing, its limits, its preparation): the last
// stroke's measures are kept, per thread, and compared point by point (O(n), far less
// than a smoothing).
DrawnMeasures drawn_measures(const std::vector<Vec2>& input) {
  thread_local std::vector<Vec2> last_input;
  thread_local DrawnMeasures last;
  thread_local bool known = false;
  if (known && input == last_input) return last;
  const double raw = spacing_of(input);
  DrawnMeasures m{perimeter(input), raw};
  if (raw > 0) {
    const std::vector<Vec2> smoothed = smooth_stroke(input, raw).ring;
    m = {perimeter(smoothed), spacing_of(smoothed)};
  }
  last_input = input;
  last = m;
  known = true;
  return m;
}

}  // namespace

double drawn_perimeter(const std::vector<Vec2>& input) { return drawn_measures(input).perimeter; }

double default_spacing(const std::vector<Vec2>& input) { return drawn_measures(input).spacing; }

double effective_spacing(const std::vector<Vec2>& input, double requested) {
  return std::min(requested, drawn_perimeter(input) / 32.0);
}

std::variant<PreparedOutline, OutlineProblem> prepare_outline(const std::vector<Vec2>& input, double requested) {
  const double spacing = effective_spacing(input, requested);
  std::vector<Vec2> raw = input;
  const std::vector<std::size_t> original = remove_repeated_points(raw);
  if (raw.size() < 3) {
    return OutlineProblem{OutlineProblem::Kind::TooFewPoints, 0, 0, {},
                          "an outline needs at least 3 distinct points, this one has " + std::to_string(raw.size())};
  }
  // Points that all lie on one line enclose nothing; say so rather than "crosses".
  Box2 box;
  for (Vec2 p : raw) box.add(p);
  const double diag = length(box.size());
  std::size_t far = 0;
  for (std::size_t i = 1; i < raw.size(); ++i)
    if (distance(raw[i], raw[0]) > distance(raw[far], raw[0])) far = i;
  double off_line = 0;
  for (Vec2 p : raw) off_line = std::max(off_line, distance_to_segment(p, raw[0], raw[far]));
  if (!(off_line > 1e-9 * diag)) {
    return OutlineProblem{OutlineProblem::Kind::ZeroArea, 0, 0, {},
                          "the outline encloses no area (its points lie on a line)"};
  }
  // Jitter finer than the smoothing scale is smoothed away before the self-crossing
  // test, so a tablet's stroke that crosses itself only in its jitter is accepted; if
  // smoothing closes a neck the stroke had open, the stroke is taken as drawn.
  SmoothedStroke stroke = smooth_stroke(raw, spacing);
  if (stroke.smoothed && !ring_is_simple(stroke.ring) && ring_is_simple(raw)) stroke = as_drawn(raw);
  if (!ring_is_simple(stroke.ring)) return crossing_problem(stroke, raw.size(), original);
  std::vector<Vec2> ring = std::move(stroke.ring);
  const double area = signed_area(ring);
  if (!(std::fabs(area) > 1e-12 * diag * diag))
    return OutlineProblem{OutlineProblem::Kind::ZeroArea, 0, 0, {}, "the outline encloses no area"};

  PreparedOutline out;
  out.spacing = spacing;
  std::vector<std::size_t> corners = std::move(stroke.corners);
  if (area < 0) {
    std::reverse(ring.begin(), ring.end());
    for (std::size_t& c : corners) c = ring.size() - 1 - c;
    std::reverse(corners.begin(), corners.end());
    out.reversed = true;
  }
  const std::vector<std::size_t> kept = simplify(ring, spacing, area);
  const std::vector<Vec2> simplified = pick(ring, kept);
  // A smoothed stroke's corners are known (a jitter the smoothing left could pass the
  // per-vertex corner test): it is resampled between them.
  corners = kept_corners(corners, kept);
  // Resampling cuts the gentle turns between corners by a chord; in a neck narrower
  // than that it could close the neck, so refine until the ring stays simple.
  for (double step = spacing; step > spacing / 64; step /= 2) {
    out.ring = stroke.smoothed ? resample_ring_between(simplified, step, corners) : resample_ring(simplified, step);
    if (out.ring.size() >= 3 && signed_area(out.ring) > 0 && ring_is_simple(out.ring)) return out;
  }
  out.ring = simplified;
  return out;
}

}  // namespace orchid

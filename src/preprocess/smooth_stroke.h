// Smoothing of a hand-drawn stroke before it is simplified and resampled, sculpture
// paper section 6.3: the outline's points are to be "evenly spaced and relatively
// smooth". A tablet samples a stroke far more densely than the outline's spacing and
// adds jitter at that fine scale, which the per-vertex corner test of resample_ring
// would keep (every jittery vertex turns by more than 30 degrees) and which can even
// make the stroke cross itself.
//
// A dense stroke is smoothed (one whose typical point is nearer its neighbour than half
// the spacing), and so is a stroke of few points that is rough (preprocess/
// stroke_roughness.h: its turning is mostly jitter's, one way and back). A clean
// polygon or curve of few points (each a point the user placed, as in every sample) is
// taken exactly as drawn.
#pragma once

#include <cstddef>
#include <vector>

#include "geometry/vec.h"

namespace orchid {

// The Gaussian's sigma for an outline resampled `spacing` apart: 3/4 of the spacing
// (half a spacing left 1% of a mitten's size in noise as bumps section 6.2 did not prune).
double smoothing_scale(double spacing);

// A stroke of few points is smoothed when it turns this many times more than its
// smoothing (every bundled sample turns at most 1.25 times more, a hundred points round
// a mitten with 1% of its size in noise over 3 times more).
inline constexpr double kRoughStroke = 1.5;

// The Gaussian's sigma that leaves jitter of standard deviation `amplitude`, on points
// `step` apart along the stroke, with a curvature of the residual of at most 0.12 /
// spacing: (amplitude * sqrt(step) * spacing / 0.12)^(2/5). Tied to the measured noise
// (stroke_roughness.h's jitter_amplitude) so that a stroke drawn with few noisy points
// is smoothed over as many of them as it needs, and a clean dense one no more than
// smoothing_scale.
double noise_scale(double amplitude, double step, double spacing);

// True when the stroke's median edge is shorter than half the spacing, or (for a stroke
// of 32 points or more, whose every edge jitter may lengthen) its length over every 4th
// point, per point, is.
bool is_dense_stroke(const std::vector<Vec2>& ring, double spacing);

struct SmoothedStroke {
  std::vector<Vec2> ring;           // the input itself when it was neither dense nor rough
  std::vector<std::size_t> source;  // for each point, the input edge (from point i to i + 1) it came from
  std::vector<std::size_t> corners;  // smoothed: the pinned corners, increasing indices into `ring`
  bool smoothed = false;
};

// The stroke as drawn, each point its own source.
SmoothedStroke as_drawn(const std::vector<Vec2>& ring);

// A closed stroke (no repeated points) that is dense or rough, resampled evenly by arc
// length and smoothed by a Gaussian of sigma smoothing_scale(spacing), or noise_scale
// if that is wider (the stroke is then smoothed twice); as_drawn otherwise. The
// Gaussian is approximated by three box filters (O(n) whatever the sigma). Jitter lengthens the stroke, so sigma is measured along the
// smoothed stroke: the stroke is smoothed again with sigma stretched by the ratio of its
// length to the smoothed one's (at most 5 passes, sigma at most a 64th of its length).
// Corners, found by stroke_corners over a window of three sigmas on a first smoothing,
// are pinned where their two sides meet: each run between two corners is smoothed on its
// own, reflected about its ends, so drawn corners stay sharp. O(n), deterministic
// (jitter_amplitude is O(n) too, by nth_element).
SmoothedStroke smooth_stroke(const std::vector<Vec2>& ring, double spacing);

}  // namespace orchid

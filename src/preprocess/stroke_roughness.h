// Whether a stroke drawn with few points is jittery, sculpture paper section 6.3 (the
// outline's points "evenly spaced and relatively smooth"). Density alone cannot tell: a
// hundred points round a mitten are about a spacing apart, like the points of a polygon
// a user placed one by one. Roughness can: a clean polygon turns at its corners, or
// gently and in one sense along a curve, and a smoothing that keeps its corners keeps
// its turning; jitter turns at every vertex, one way and back, and a smoothing that
// removes it removes nearly all of that turning.
#pragma once

#include <vector>

#include "geometry/vec.h"

namespace orchid {

// The closed ring's total absolute turning: the sum over its vertices of the turn, in
// radians, between the edge in and the edge out (2 pi for a convex ring). O(n).
double absolute_turning(const std::vector<Vec2>& ring);

// How many vertices turn the other way from the vertex before them. Jitter's turns
// cancel, so they reverse at about every other vertex; a clean curve reverses only at
// its inflections. O(n).
std::size_t turn_reversals(const std::vector<Vec2>& ring);

// How many times more the stroke as drawn turns than `smoothed` (the same stroke
// smoothed, its corners kept): about 1 for a clean polygon or curve, several for a
// jittery one. 1 when `smoothed` does not turn.
double roughness(const std::vector<Vec2>& drawn, const std::vector<Vec2>& smoothed);

// An estimate of the jitter's amplitude: the standard deviation of the points' offsets
// across the stroke. Each point's signed distance from the chord between the points `k`
// before and after it is the offset minus the mean of theirs (a variance of 1.5
// offsets' for independent offsets) plus a bias of the stroke's own bend; the chord
// must be longer than the jitter (k of about half a spacing's worth of points), or it
// runs across the stroke rather than along it and the offsets are not measured across; the median absolute deviation of those
// distances from their median ignores both the bend and the few drawn corners. 0 for a
// clean stroke. O(n), deterministic.
double jitter_amplitude(const std::vector<Vec2>& ring, std::size_t k = 1);

}  // namespace orchid

// Corners of a hand-drawn stroke, found over a window of arc length rather than per
// vertex (sculpture paper section 6.3 wants the points "evenly spaced and relatively
// smooth"; a tablet's jitter turns by more than any corner threshold at every vertex,
// but not over a window longer than the jitter).
#pragma once

#include <cstddef>
#include <vector>

#include "geometry/vec.h"

namespace orchid {

// The turn, in radians (0 to pi), between the chord from ring[i - window] to ring[i]
// and the chord from ring[i] to ring[i + window] (indices modulo the ring's size).
double turn_over_window(const std::vector<Vec2>& ring, std::size_t i, std::size_t window);

// The corners of a closed ring sampled evenly: the points whose turn over `window`
// samples exceeds `corner_degrees`, one per run of such consecutive points (the one
// that turns most, the first of equals). Increasing indices; empty if there is none or
// the window is not shorter than half the ring. O(n).
std::vector<std::size_t> stroke_corners(const std::vector<Vec2>& ring, std::size_t window,
                                        double corner_degrees = 30.0);

}  // namespace orchid

// Closed polylines (outlines) in the plane: measures, orientation and the two
// preprocessing steps of the sculpture paper, section 6.3 (Douglas-Peucker
// simplification and resampling to equal spacing).
//
// An outline is a ring: point i joins point i+1 and the last joins the first;
// the first point is not repeated at the end.
#pragma once

#include <cstddef>
#include <vector>

#include "geometry/vec.h"

namespace orchid {

// The signed area (shoelace); positive when counter-clockwise.
double signed_area(const std::vector<Vec2>& ring);
double perimeter(const std::vector<Vec2>& ring);

// Removes points equal to their predecessor (and a last point equal to the first).
// Returns, for every kept point, the index it had in `ring`.
std::vector<std::size_t> remove_repeated_points(std::vector<Vec2>& ring);

// Douglas-Peucker (Douglas and Peucker 1973, the paper's [17]) on a ring: keeps the
// points needed so that no dropped point lies farther than `tolerance` from the
// simplified ring. The ring is split at its point 0, the point farthest from it and
// every 1024th point, and each chain is simplified iteratively (no recursion, and at
// worst O(1024 n) for an outline that makes Douglas-Peucker quadratic).
// Returns the indices of the kept points in increasing order.
std::vector<std::size_t> douglas_peucker_ring(const std::vector<Vec2>& ring, double tolerance);

// Resamples a ring so that consecutive points are (nearly) `spacing` apart along the
// ring. Corners, points where the ring turns by more than `corner_degrees`, are kept
// exactly; the stretches between them are each divided into equal arcs no longer
// than `spacing`. A ring with no corner is resampled from its point 0.
std::vector<Vec2> resample_ring(const std::vector<Vec2>& ring, double spacing,
                                double corner_degrees = 30.0);

// resample_ring with the corners given (increasing indices into `ring`), not found.
std::vector<Vec2> resample_ring_between(const std::vector<Vec2>& ring, double spacing,
                                        std::vector<std::size_t> corners);

// The point at fraction s (0 to 1) of an open polyline's length.
Vec2 point_at_fraction(const std::vector<Vec2>& line, double s);

// Even-odd point-in-polygon test; points on the boundary may go either way.
bool point_in_ring(const std::vector<Vec2>& ring, Vec2 p);

// The point of the ring's boundary nearest to p.
Vec2 nearest_point_on_ring(const std::vector<Vec2>& ring, Vec2 p);

// Distance from p to the segment ab.
double distance_to_segment(Vec2 p, Vec2 a, Vec2 b);

}  // namespace orchid

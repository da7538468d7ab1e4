// Test shapes, sized in millimetres like real petals.
#pragma once

#include <vector>

#include "geometry/vec.h"

namespace orchid::test {

// A regular polygon (counter-clockwise) of n points and radius r about c.
std::vector<Vec2> circle(std::size_t n, double r, Vec2 c = {0, 0});
// An axis-aligned rectangle, counter-clockwise from its lower-left corner.
std::vector<Vec2> rectangle(double w, double h, Vec2 lo = {0, 0});
// A star-like wavy ring r(t) = r (1 + a sin(k t)), n points, counter-clockwise.
std::vector<Vec2> wavy(std::size_t n, double r, double a, int k);
// A dumbbell: two discs joined by a narrow neck, sampled at about `spacing`.
std::vector<Vec2> dumbbell(double spacing);

// samples/cutouts/mitten.json's outline (drawn at detail 0.8) and star.json's (detail 1).
std::vector<Vec2> mitten();
std::vector<Vec2> star();
// A hand-drawn version of a polygon: n points evenly spaced along it by arc length, each
// moved along the normal of its edge by a uniform random offset in [-noise, noise]
// (std::mt19937 seeded with `seed`, so the same on every platform).
std::vector<Vec2> jittery(const std::vector<Vec2>& polygon, std::size_t n, double noise, unsigned seed);

}  // namespace orchid::test

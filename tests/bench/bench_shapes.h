// Outlines for the benchmarks: a wavy five-lobed petal of n points, sized in mm.
#pragma once

#include <cmath>
#include <random>
#include <vector>

#include "geometry/vec.h"

namespace orchid::bench {

inline std::vector<Vec2> wavy_outline(std::size_t n) {
  std::vector<Vec2> out;
  out.reserve(n);
  for (std::size_t i = 0; i < n; ++i) {
    const double t = 2 * M_PI * static_cast<double>(i) / static_cast<double>(n);
    const double r = 20 * (1 + 0.3 * std::sin(5 * t));
    out.push_back({r * std::cos(t), r * std::sin(t)});
  }
  return out;
}

// A tablet's circle: n points round radius 10 mm, each off the circle by up to
// +-0.15 mm (std::mt19937, the same on every platform).
inline std::vector<Vec2> jittery_circle(std::size_t n) {
  std::mt19937 rng(12);
  std::vector<Vec2> out;
  out.reserve(n);
  for (std::size_t i = 0; i < n; ++i) {
    const double t = 2 * M_PI * static_cast<double>(i) / static_cast<double>(n);
    const double r = 10 + 0.3 * (static_cast<double>(rng()) / 4294967296.0 - 0.5);
    out.push_back({r * std::cos(t), r * std::sin(t)});
  }
  return out;
}

// The spacing at which resampling keeps about n points on that outline.
inline double spacing_for(const std::vector<Vec2>& ring) {
  double len = 0;
  for (std::size_t i = 0; i < ring.size(); ++i) len += distance(ring[i], ring[(i + 1) % ring.size()]);
  return len / static_cast<double>(ring.size());
}

}  // namespace orchid::bench

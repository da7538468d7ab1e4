// Outlines the cutout stage's tests share, and the prepared rings made of them.
#pragma once

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <variant>
#include <vector>

#include "cutout/fold_analysis.h"
#include "preprocess/outline.h"

namespace orchid::test {

// A prepared outline (preprocess/outline.h): counter-clockwise, resampled at `spacing`.
inline std::vector<Vec2> prepared(const std::vector<Vec2>& outline, double spacing) {
  auto p = prepare_outline(outline, spacing);
  EXPECT_TRUE(std::holds_alternative<PreparedOutline>(p));
  return std::holds_alternative<PreparedOutline>(p) ? std::get<PreparedOutline>(p).ring : std::vector<Vec2>{};
}

inline FoldAnalysis analyze(const std::vector<Vec2>& outline, double spacing, Vec2 head = {0, 0}) {
  return analyze_folds(prepared(outline, spacing), head);
}

// n points of the ring r(t), t the angle.
inline std::vector<Vec2> polar(std::size_t n, double (*r)(double)) {
  std::vector<Vec2> out;
  for (std::size_t i = 0; i < n; ++i) {
    const double t = 2 * M_PI * static_cast<double>(i) / static_cast<double>(n);
    out.push_back({r(t) * std::cos(t), r(t) * std::sin(t)});
  }
  return out;
}

// Three lobes reaching radius 20, their bases (the concavities) at radius 4.
inline std::vector<Vec2> trefoil() {
  return polar(120, [](double t) { return 12 + 8 * std::cos(3 * t); });
}

// An H: two uprights 4 wide joined by a bar 4 high, so two junctions and a corridor.
inline std::vector<Vec2> h_shape() {
  return {{-12, -15}, {-8, -15}, {-8, -2}, {8, -2}, {8, -15}, {12, -15},
          {12, 15},   {8, 15},   {8, 2},   {-8, 2}, {-8, 15}, {-12, 15}};
}

// Section 6.3's U: concavities but, after pruning, no junction.
inline std::vector<Vec2> u_shape() {
  return {{-10, -10}, {10, -10}, {10, 10}, {5, 10}, {5, -5}, {-5, -5}, {-5, 10}, {-10, 10}};
}

// A strip 4 long and about 1 wide, its points along both sides one apart; the top's
// points are nudged so that no four are cocircular and its triangulation is unique.
inline std::vector<Vec2> nudged_strip() {
  return {{0, 0}, {1, 0}, {2, 0}, {3, 0}, {4, 0}, {4, 1}, {3, 1.01}, {2, 1}, {1, 1.01}, {0, 1}};
}

inline std::size_t count_kind(const std::vector<FoldAxis>& axes, FoldAxis::Kind kind) {
  return static_cast<std::size_t>(
      std::count_if(axes.begin(), axes.end(), [&](const FoldAxis& x) { return x.kind == kind; }));
}

inline std::size_t count_class(const TeddyTriangulation& t, TriangleClass c, bool after_pruning) {
  std::size_t n = 0;
  for (std::size_t i = 0; i < t.classes.size(); ++i)
    if (after_pruning ? !t.pruned[i] && t.reclassified[i] == c : t.classes[i] == c) ++n;
  return n;
}

}  // namespace orchid::test

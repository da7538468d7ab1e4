// The first half of planning a part's folds and creases (sculpture paper sections 6.4,
// 6.5 and 9), which needs only its outline and fold analysis: the area each operation
// folds (picked from the analysis, or a crease's piece, the crease made from the ring)
// and so the lines they turn about. The part's level-of-detail mesh is built after, with
// those lines as its edges (cutout/cutout_surface.h); sculpt/fold_plan.h then plans the
// folds on it.
#pragma once

#include <cstddef>
#include <optional>
#include <vector>

#include "base/problems.h"
#include "sculpt/crease.h"
#include "sculpt/part.h"

namespace orchid {

// A fold or crease of a part, with its index among all the flower's operations.
struct ShapingOp {
  std::size_t index = 0;
  const Operation* op = nullptr;
};

struct FoldTargets {
  FoldSites sites;                        // the analysis's, then each crease's, as made
  std::size_t analysis_axes = 0;          // sites.axes past these are the creases', one each
  std::vector<Crease> creases;            // in the operations' order (Part::creases)
  std::vector<std::optional<int>> areas;  // per operation: the area of `sites` it folds
  std::vector<Problems> problems;         // per operation: why it has none

  explicit FoldTargets(const FoldAnalysis& analysis)
      : sites(analysis), analysis_axes(analysis.axes.size()) {}
  bool all_found() const;
};

// The targets of `ops` on `part` (its analysis and id; its flat layout is not used): a
// fold picks the smallest foldable area under its "at", a crease is made across the
// analysis's ring and lifts the piece holding its "side". Each operation that cannot be
// done has no area and its problem placed.
FoldTargets pick_fold_targets(const std::vector<ShapingOp>& ops, const Part& part);

// The hinge of every axis the targets fold about, each once, in the order of the axes
// (so the mesh does not depend on the order the operations are listed in):
// an analysis axis's segment (a default axis's may end beyond the outline), a crease's
// crease_hinge.
std::vector<std::vector<Vec2>> hinge_lines(const FoldTargets& targets);

}  // namespace orchid

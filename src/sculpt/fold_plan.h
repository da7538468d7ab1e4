// Planning a part's folds and creases (sculpture paper sections 6.4, 6.5, 7.2 and 9):
// for each operation the area it folds, the fold's line, side, law and angle, the
// vertices that move, and how deep the area nests, so that children fold before the
// areas that hold them.
#pragma once

#include <cstddef>
#include <optional>
#include <vector>

#include "base/problems.h"
#include "document/operation.h"
#include "sculpt/crease.h"
#include "sculpt/fold.h"
#include "sculpt/fold_targets.h"
#include "sculpt/part.h"

namespace orchid {

struct PlannedFold {
  std::size_t operation = 0;  // its index among all the flower's operations
  bool crease = false;
  FoldSpec spec;              // angle included
  std::vector<char> moving;   // per vertex of the part's flat layout
  int area = 0;               // the area it folds, among the part's fold sites
  int axis = 0;               // that area's axis, among the fold sites' axes
  int depth = 0;              // larger areas whose stretch of the ring holds the area's
  // A curved crease's hinge polyline, its lifted piece on its left (sculpt/curved_crease.h);
  // empty for folds and straight creases, which turn about spec's line.
  std::vector<Vec2> hinge;
};

struct FoldPlan {
  std::vector<PlannedFold> folds;  // in the order they are done: deeper areas first, else as listed
  std::vector<Crease> creases;     // the creases made, in the operations' order (Part::creases)
};

// The plan of the folds and creases `ops` on `part` (its flat layout, its analysis, no
// creases yet), its sheet lying at height plane_z, given their `targets`
// (sculpt/fold_targets.h, picked from the same ops): a fold lifts its area by its angle,
// or by the angle that shows its drag; a crease lifts the piece holding its "side" as a
// hinge (rigidity 1). nullopt if any operation cannot be done, each such problem placed
// at its operation, in the operations' order.
std::optional<FoldPlan> plan_folds(const FoldTargets& targets, const std::vector<ShapingOp>& ops, const Part& part,
                                   double plane_z, Problems& problems);

// The same, the targets picked first (on a part whose mesh was built without them).
std::optional<FoldPlan> plan_folds(const std::vector<ShapingOp>& ops, const Part& part, double plane_z,
                                   Problems& problems);

}  // namespace orchid

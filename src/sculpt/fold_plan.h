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
#include "sculpt/part.h"

namespace orchid {

// A fold or crease of a part, with its index among all the flower's operations.
struct ShapingOp {
  std::size_t index = 0;
  const Operation* op = nullptr;
};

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
// creases yet), its sheet lying at height plane_z. A fold picks the smallest area under
// its "at" and lifts it by its angle, or by the angle that shows its drag; a crease lifts
// the piece holding its "side" as a hinge (rigidity 1). nullopt if any operation cannot
// be done, each such problem placed at its operation.
std::optional<FoldPlan> plan_folds(const std::vector<ShapingOp>& ops, const Part& part, double plane_z,
                                   Problems& problems);

}  // namespace orchid

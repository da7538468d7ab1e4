// Folding a part (sculpture paper sections 6.4, 6.5 and 9): its folds and creases
// planned (sculpt/fold_plan.h), then done in that order on its surface, each fold
// carrying whatever was folded before it, and recorded for the analysis.
#pragma once

#include <vector>

#include "base/problems.h"
#include "sculpt/fold_plan.h"
#include "sculpt/part.h"

namespace orchid {

// Folds `part`'s surface (its sheet lying at height plane_z) by the folds and creases
// `ops`, children before parents; keeps its creases (Part::creases), records each fold
// (Part::folds, with its stretch figures when `fold_stretch`) and recomputes the normals.
// Nothing to do when `ops` is empty. false, the part unchanged, if any operation cannot
// be done (its problem placed).
bool fold_part(Part& part, const std::vector<ShapingOp>& ops, double plane_z, Problems& problems, bool fold_stretch);

// The same, with the ops' targets picked before the part's mesh was built about their
// hinges (sculpt/fold_targets.h, cutout/cutout_surface.h).
bool fold_part(Part& part, const FoldTargets& targets, const std::vector<ShapingOp>& ops, double plane_z,
               Problems& problems, bool fold_stretch);

}  // namespace orchid

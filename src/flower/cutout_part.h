// A paper cutout from its outline (sculpture paper sections 5 and 6): the prepared ring
// cut into a level-of-detail sheet, its fold analysis made, laid flat on its plane,
// folded and creased by its operations, and snapped to the head.
#pragma once

#include <optional>
#include <vector>

#include "base/problems.h"
#include "document/document.h"
#include "flower/flower.h"
#include "sculpt/fold_plan.h"
#include "sculpt/part.h"

namespace orchid {

// The cutout part of `c` on the plane at height plane_z, shaped by `ops` (its folds and
// creases). nullopt, the problems placed, when its outline cannot be paper or an
// operation cannot be done.
std::optional<Part> build_cutout_part(const Document& doc, const Component& c, const std::vector<ShapingOp>& ops,
                                      double plane_z, const BuildLimits& limits, Problems& problems);

}  // namespace orchid

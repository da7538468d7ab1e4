// A column (DESIGN.md section 3): a closed body inflated from its outline about the
// chordal axis of its fold analysis (surface/column.h), snapped to the head. It takes
// poses, not folds.
#pragma once

#include <optional>
#include <vector>

#include "base/problems.h"
#include "document/document.h"
#include "flower/flower.h"
#include "sculpt/fold_plan.h"
#include "sculpt/part.h"

namespace orchid {

// The column part of `c`, built on the plane at height plane_z. nullopt, the
// problem placed, when its outline cannot be paper or `ops` would fold it.
std::optional<Part> build_column_part(const Document& doc, const Component& c, const std::vector<ShapingOp>& ops,
                                      double plane_z, const BuildLimits& limits, Problems& problems);

}  // namespace orchid

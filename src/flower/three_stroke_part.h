// A three-stroke petal or sepal (orchid paper section 3.3): a B-spline surface from its
// axis and edge strokes and their modifiers (surface/petal.h), whose flat layout folds
// and creases as a cutout's does, snapped to the head.
#pragma once

#include <optional>
#include <vector>

#include "base/problems.h"
#include "document/document.h"
#include "sculpt/fold_plan.h"
#include "sculpt/part.h"

namespace orchid {

// The three-stroke part of `c` on the plane at height plane_z, shaped by `ops` (its
// folds and creases, with their stretch figures when `fold_stretch`). nullopt, the
// problem placed, when the strokes enclose no sheet or an operation cannot be done.
std::optional<Part> build_three_stroke_part(const Document& doc, const Component& c, const std::vector<ShapingOp>& ops,
                                            double plane_z, bool fold_stretch, Problems& problems);

}  // namespace orchid

// A labellum built from its profile (orchid paper section 3.4): the outline seen from
// the front, with a rippled lip (surface/labellum.h), snapped to the head. Not flat, so
// it takes poses, not folds (DESIGN.md section 3).
#pragma once

#include <optional>
#include <vector>

#include "base/problems.h"
#include "document/document.h"
#include "sculpt/fold_plan.h"
#include "sculpt/part.h"

namespace orchid {

// The profile part of `c`, raised onto the plane at height plane_z. nullopt, the
// problem placed, when the profile has no height or `ops` would fold it.
std::optional<Part> build_profile_part(const Document& doc, const Component& c, const std::vector<ShapingOp>& ops,
                                       double plane_z, Problems& problems);

}  // namespace orchid

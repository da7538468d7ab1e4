// A component's outline made ready for a cutout or a column to be built on: within the
// part limits (flower/part_limits.h) and prepared (preprocess/outline.h: smoothed,
// oriented, resampled), or the reason it cannot be, placed in the document.
#pragma once

#include <optional>

#include "base/problems.h"
#include "document/document.h"
#include "flower/flower.h"
#include "preprocess/outline.h"

namespace orchid {

// The prepared outline of `c`; nullopt, the problem placed at the outline (a
// self-crossing at the offending point) or at its detail, when it cannot be paper.
std::optional<PreparedOutline> part_outline(const Document& doc, const Component& c, const BuildLimits& limits,
                                            Problems& problems);

}  // namespace orchid

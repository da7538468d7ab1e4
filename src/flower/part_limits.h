// The limits a part's outline must keep before anything is built on it: large enough,
// against its distance from the origin, for glTF's float32 positions, and a detail that
// puts no absurd number of points on it or inside it (BuildLimits).
#pragma once

#include <optional>

#include "base/problems.h"
#include "document/document.h"
#include "flower/flower.h"

namespace orchid {

// The spacing the outline of `c` is resampled at: its detail, or the default for it
// (preprocess/outline.h) kept to at most budget::kDefaultOutlinePoints points, and at
// most a 32nd of the perimeter (effective_spacing). Positive for any outline.
double outline_spacing(const Component& c);

// The spacing the outline of `c` (at least 3 points) is to be resampled at, its detail
// or the default for it (preprocess/outline.h), within those limits. nullopt otherwise,
// the problem placed at the outline or at its detail.
std::optional<double> limited_spacing(const Document& doc, const Component& c, const BuildLimits& limits,
                                      Problems& problems);

}  // namespace orchid

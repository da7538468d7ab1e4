// The whole command's work budget (DESIGN.md section 5, base/budget.h): the outline
// points, the triangles and the operations a document and its --ops files ask for,
// estimated from the strokes alone and checked before any part is built, so that a
// request of minutes is refused in microseconds.
#pragma once

#include <string>
#include <vector>

#include "base/problems.h"
#include "document/document.h"
#include "flower/flower.h"
#include "flower/part_names.h"

namespace orchid {

// What one component asks for, estimated up front: the points on its outline after
// resampling, the triangles of its mesh (outline points + 2 x lattice points for a
// cutout, twice that and the collar's for a column's closed body, the fixed grid of a
// three-stroke or profile surface).
struct WorkEstimate {
  double points = 0;
  double triangles = 0;
};
WorkEstimate estimate_work(const Component& c);

// Whether every outline keeps its part's limits (flower/part_limits.h), and the flower `names` lists (its components and their copies), with the
// operations `all`, keeps within `limits`' command budget: the points of every part,
// the triangles of every part and copy plus those each operation moves again (a fold
// or crease three times when its stretch is worked out), and the number of operations.
// A refusal says the number, the budget and the largest contributor, placed at it.
bool within_work_budget(const Document& doc, const PartNames& names, const std::vector<const Operation*>& all,
                        const BuildLimits& limits, Problems& problems);

}  // namespace orchid

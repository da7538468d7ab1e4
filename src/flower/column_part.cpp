// A column part: a body inflated from the prepared outline.
#include "flower/column_part.h"

#include "cutout/teddy_pruning.h"
#include "flower/new_part.h"
#include "flower/part_outline.h"
#include "sculpt/snap.h"
#include "surface/column.h"
#include "surface/column_layout.h"

namespace orchid {

std::optional<Part> build_column_part(const Document& doc, const Component& c, const std::vector<ShapingOp>& ops,
                                      double plane_z, const BuildLimits& limits, Problems& problems) {
  const std::optional<PreparedOutline> outline = part_outline(doc, c, limits, problems);
  if (!outline) return std::nullopt;
  // A closed body, not a sheet: it takes poses, not folds (DESIGN.md section 3).
  if (!ops.empty()) {
    ops[0].op->problem(problems, ops[0].op->offset,
                       "a column is a body inflated from its outline, not a flat sheet, and cannot be folded");
    return std::nullopt;
  }
  Part part = new_part(c, SurfaceKind::Inflated);
  part.mesh = build_column(column_layout(outline->ring, outline->spacing), teddy_triangulation(outline->ring), plane_z);
  if (c.snap) snap_to_head(part.mesh, outline->ring, doc.head);
  return part;
}

}  // namespace orchid

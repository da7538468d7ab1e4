// A three-stroke part: its B-spline sheet, folded by its flat layout.
#include "flower/three_stroke_part.h"

#include <algorithm>

#include "cgal/ring_is_simple.h"
#include "cutout/fold_analysis.h"
#include "flower/new_part.h"
#include "geometry/polyline.h"
#include "sculpt/fold_part.h"
#include "sculpt/snap.h"
#include "surface/petal.h"

namespace orchid {

// The modifiers' warp is carried by the folds, as each vertex's offset from its flat
// position turns with the sheet.
std::optional<Part> build_three_stroke_part(const Document& doc, const Component& c, const std::vector<ShapingOp>& ops,
                                            double plane_z, bool fold_stretch, Problems& problems) {
  PetalSurface petal = build_petal(c.axis.points, c.left.points, c.right.points, c.modifiers);
  // Both edges on one side of the axis make a sheet folded back over itself: its layout
  // has triangles turned clockwise.
  const auto& v = petal.layout.vertices;
  const bool folded_over = std::any_of(petal.layout.triangles.begin(), petal.layout.triangles.end(), [&](const Triangle& t) {
    return cross(v[t[1]] - v[t[0]], v[t[2]] - v[t[0]]) < 0;
  });
  if (petal.outline.size() < 3 || !(signed_area(petal.outline) > 0) || folded_over || !ring_is_simple(petal.outline)) {
    doc.problem(problems, c.axis.offset, c.id,
                "the axis and edge strokes do not enclose a sheet (draw the left edge on the axis's left, the right on "
                "its right, each from the base to the tip, not crossing)");
    return std::nullopt;
  }
  Part part = new_part(c, SurfaceKind::ThreeStroke);
  part.analysis = analyze_folds(petal.outline, doc.head);
  part.flat = std::move(petal.layout);
  part.mesh = std::move(petal.mesh);
  for (Vec3& p : part.mesh.positions) p.z += plane_z;
  if (!fold_part(part, ops, plane_z, problems, fold_stretch)) return std::nullopt;
  if (c.snap) snap_to_head(part.mesh, petal.outline, doc.head);
  return part;
}

}  // namespace orchid

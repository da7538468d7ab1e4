// A cutout part: cut, analysed, laid flat, folded, snapped.
#include "flower/cutout_part.h"

#include "cutout/cutout_surface.h"
#include "flower/new_part.h"
#include "flower/part_outline.h"
#include "geometry/sharp_edges.h"
#include "sculpt/fold_part.h"
#include "sculpt/fold_targets.h"
#include "sculpt/snap.h"

namespace orchid {
namespace {

constexpr double kSharpCreaseDegrees = 30;  // as modelling tools' auto-smooth

// The flat mesh laid on its layer's plane, facing the viewer, uvs spanning its bounds.
Mesh3 lay_flat(const FlatMesh& flat, double z) {
  Box2 box;
  for (Vec2 p : flat.vertices) box.add(p);
  const Vec2 size = box.size();
  Mesh3 mesh;
  mesh.positions.reserve(flat.vertices.size());
  for (Vec2 p : flat.vertices) {
    mesh.positions.push_back({p.x, p.y, z});
    mesh.normals.push_back({0, 0, 1});
    // Image rows run down, canvas y runs up.
    mesh.uvs.push_back({size.x > 0 ? (p.x - box.lo.x) / size.x : 0, size.y > 0 ? (box.hi.y - p.y) / size.y : 0});
  }
  mesh.triangles = flat.triangles;
  return mesh;
}

}  // namespace

std::optional<Part> build_cutout_part(const Document& doc, const Component& c, const std::vector<ShapingOp>& ops,
                                      double plane_z, const BuildLimits& limits, Problems& problems) {
  const std::optional<PreparedOutline> outline = part_outline(doc, c, limits, problems);
  if (!outline) return std::nullopt;
  Part part = new_part(c, SurfaceKind::Cutout);
  part.analysis = analyze_folds(outline->ring, doc.head);
  // The folds' hinges first, so that the mesh has them as edges (sculpture paper 6.4, 9).
  const FoldTargets targets = pick_fold_targets(ops, part);
  // (When an operation has no target the part is not folded: fold_part says why, and
  // the mesh need not pay for the hinges of the others.)
  part.flat = build_cutout_surface(outline->ring, outline->spacing,
                                   targets.all_found() ? hinge_lines(targets) : std::vector<std::vector<Vec2>>{});
  part.mesh = lay_flat(part.flat, plane_z);
  if (!fold_part(part, targets, ops, plane_z, problems, limits.fold_stretch)) return std::nullopt;
  // A hinge turned through more than this shows as a crease, not a shading band.
  if (!part.folds.empty()) split_sharp_edges(part.mesh, kSharpCreaseDegrees);
  if (c.snap) snap_to_head(part.mesh, outline->ring, doc.head);
  return part;
}

}  // namespace orchid

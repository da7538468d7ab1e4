// A part's folds done in the order of its plan, children carried by their parents.
#include "sculpt/fold_part.h"

#include <cmath>
#include <optional>

#include "geometry/mesh_normals.h"
#include "sculpt/curved_crease.h"
#include "sculpt/fold.h"
#include "sculpt/fold_stretch.h"

namespace orchid {
namespace {

// Where each vertex hangs from: itself, until a fold moves it; then the foot of its
// flat position on that fold's axis, so that a later (parent) fold carries the folded
// child as a whole from its hinge instead of bending it again.
// Two folds about one axis compound, so a vertex hangs from its anchor only for folds
// about other axes.
class Anchors {
 public:
  explicit Anchors(const std::vector<Vec2>& flat) : flat_(flat), anchors_(flat), axis_(flat.size()) {}

  // Where each vertex hangs from in a fold about `axis`.
  std::vector<Vec2> for_axis(int axis) const {
    std::vector<Vec2> hang(anchors_.size());
    for (std::size_t i = 0; i < anchors_.size(); ++i) hang[i] = axis_[i] && *axis_[i] != axis ? anchors_[i] : flat_[i];
    return hang;
  }

  // After fold `f`: the vertices it moved hang from its axis, unless they already did.
  void folded(const PlannedFold& f) {
    for (std::size_t i = 0; i < anchors_.size(); ++i)
      if (f.moving[i] && axis_[i] != f.axis) {
        const Vec2 p = flat_[i];
        anchors_[i] = f.hinge.empty() ? p - f.spec.normal * dot(p - f.spec.origin, f.spec.normal) : hinge_foot(f.hinge, p);
        axis_[i] = f.axis;
      }
  }

 private:
  const std::vector<Vec2>& flat_;
  std::vector<Vec2> anchors_;
  std::vector<std::optional<int>> axis_;  // of the fold each vertex hangs from, if any
};

FoldRecord record_of(const PlannedFold& f, const FlatMesh& flat, const std::vector<Vec3>& unfolded, bool fold_stretch) {
  FoldRecord record;
  record.operation = f.operation;
  record.crease = f.crease;
  record.area = f.area;
  record.angle_degrees = f.spec.angle * 180 / M_PI;
  if (fold_stretch && !f.hinge.empty()) {  // a curved crease: a hinge under both laws
    record.stretch_linear = record.stretch_isometric =
        curved_crease_stretch(f.hinge, f.spec.angle, f.spec.plane_z, flat, f.moving, unfolded);
  } else if (fold_stretch) {
    const FoldStretch stretch = orchid::fold_stretch(f.spec, flat, f.moving, unfolded);
    record.stretch_linear = stretch.linear;
    record.stretch_isometric = stretch.isometric;
  }
  return record;
}

}  // namespace

bool fold_part(Part& part, const std::vector<ShapingOp>& ops, double plane_z, Problems& problems, bool fold_stretch) {
  if (ops.empty()) return true;
  return fold_part(part, pick_fold_targets(ops, part), ops, plane_z, problems, fold_stretch);
}

bool fold_part(Part& part, const FoldTargets& targets, const std::vector<ShapingOp>& ops, double plane_z,
               Problems& problems, bool fold_stretch) {
  if (ops.empty()) return true;
  std::optional<FoldPlan> plan = plan_folds(targets, ops, part, plane_z, problems);
  if (!plan) return false;
  std::vector<Vec3> unfolded;  // the unfolded sheet, for the stretch figures
  if (fold_stretch)
    for (Vec2 p : part.flat.vertices) unfolded.push_back({p.x, p.y, plane_z});
  Anchors anchors(part.flat.vertices);
  for (const PlannedFold& f : plan->folds) {
    if (f.hinge.empty())
      apply_fold(f.spec, anchors.for_axis(f.axis), f.moving, part.mesh.positions, &part.flat.vertices);
    else  // each vertex turns about the hinge line of where it lies on the flat sheet
      apply_curved_crease(f.hinge, f.spec.angle, plane_z, part.flat.vertices, f.moving, part.mesh.positions);
    anchors.folded(f);
    part.folds.push_back(record_of(f, part.flat, unfolded, fold_stretch));
  }
  part.creases = std::move(plan->creases);
  recompute_normals(part.mesh);
  return true;
}

}  // namespace orchid

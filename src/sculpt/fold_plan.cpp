// Planning folds and creases: which area, about which line, toward which side, by what
// angle, in what order (sculpture paper sections 6.4, 6.5, 7.2 and 9).
#include "sculpt/fold_plan.h"

#include <algorithm>
#include <cmath>
#include <variant>

#include "sculpt/hinge_flood.h"
#include "sculpt/mesh_flood.h"

namespace orchid {
namespace {

// The fold about `axis` of the area whose polygon is `perimeter`, with the operation's
// law and options; its angle is left to fold_angle.
FoldSpec spec_about(const FoldAxis& axis, const std::vector<Vec2>& perimeter, double plane_z, const Operation& op) {
  FoldSpec spec;
  Vec2 dir = axis.to - axis.from;
  dir = dir * (1 / length(dir));
  spec.origin = axis.from;
  spec.direction = dir;
  spec.normal = {-dir.y, dir.x};
  // The side that moves is the area's: its point farthest from the axis line says which
  // (not the picked point, which may lie on the axis).
  double farthest = 0;
  for (Vec2 p : perimeter) {
    const double d = dot(p - axis.from, spec.normal);
    if (std::fabs(d) > std::fabs(farthest)) farthest = d;
  }
  if (farthest < 0) spec.normal = spec.normal * -1;
  spec.plane_z = plane_z;
  const FoldOp* fold = std::get_if<FoldOp>(&op.action);
  spec.law = fold ? fold->law : FoldLaw::Linear;
  // A crease is a hinge: the paper turns about it as a whole (rigidity 1).
  spec.arc = fold ? fold->arc : 0.5;
  spec.rigidity = fold ? fold->rigidity : 1.0;
  return spec;
}

// The fold's angle in radians: the operation's, or for a fold by drag the one that makes
// "at" look dragged (section 7.2), the vertices `moving` of `flat` setting its reach.
std::optional<double> fold_angle(const Operation& op, const FoldSpec& spec, const std::vector<char>& moving,
                                 const FlatMesh& flat, Problems& problems) {
  if (const CreaseOp* crease = std::get_if<CreaseOp>(&op.action)) return crease->angle * M_PI / 180;
  const FoldOp* fold = std::get_if<FoldOp>(&op.action);
  if (fold && fold->angle) return *fold->angle * M_PI / 180;
  if (!fold || !fold->drag) {  // the reader never makes one; a document built in code might
    op.problem(problems, op.offset, "a fold needs an \"angle\" or a \"drag\"");
    return std::nullopt;
  }
  double dmax = 0;
  for (std::size_t i = 0; i < moving.size(); ++i)
    if (moving[i]) dmax = std::max(dmax, std::fabs(dot(flat.vertices[i] - spec.origin, spec.normal)));
  const std::optional<double> dragged = angle_from_drag(spec, fold->at, *fold->drag, dmax);
  if (!dragged) op.problem(problems, fold->drag_offset, "a drag away from the fold axis cannot fold the area: drag toward it");
  return dragged;
}

// How deep areas[index] nests among all the part's areas, the analysis's and the creases'
// pieces alike (each a stretch of the ring of `ring_size` vertices): the number of larger
// areas whose stretch holds its stretch. Deeper areas fold first, so whatever holds them
// carries them.
int depth_of(const std::vector<FoldableArea>& areas, std::size_t index, std::size_t ring_size) {
  const std::size_t n = ring_size;
  auto inside = [&](const FoldableArea& x, const FoldableArea& y) {  // x's stretch within y's
    if (y.whole) return true;
    if (x.whole) return false;
    return area_holds_ring_vertex(y, x.ring_begin, n) && area_holds_ring_vertex(y, x.ring_end, n) &&
           (x.ring_begin + n - y.ring_begin) % n <= (x.ring_end + n - y.ring_begin) % n;
  };
  const FoldableArea& area = areas[index];
  int depth = 0;
  for (std::size_t i = 0; i < areas.size(); ++i)
    if (i != index && areas[i].area > area.area && inside(area, areas[i])) ++depth;
  return depth;
}

// A curved crease's hinge with its lifted piece on its left: the pieces follow the ring
// (counter-clockwise), so piece 1 lies left of the hinge in the line's order, piece 0 right.
std::vector<Vec2> lifted_on_left(const Crease& crease) {
  std::vector<Vec2> hinge = crease_hinge(crease);
  if (crease.lifted == 0) std::reverse(hinge.begin(), hinge.end());
  return hinge;
}

// The fold of sites.areas[area_index] that `shaping` asks for (`crease`: the crease it
// lifts a piece of, if it is one).
std::optional<PlannedFold> plan_fold(const ShapingOp& shaping, int area_index, const FoldSites& sites, const Part& part,
                                     const VertexNeighbours& next, double plane_z, const Crease* crease,
                                     Problems& problems) {
  const Operation& op = *shaping.op;
  const FoldableArea& area = sites.areas[static_cast<std::size_t>(area_index)];
  const FoldAxis& axis = sites.axes[static_cast<std::size_t>(area.axis)];
  PlannedFold f;
  f.operation = shaping.index;
  f.crease = std::holds_alternative<CreaseOp>(op.action);
  f.area = area_index;
  f.axis = area.axis;
  f.spec = spec_about(axis, area_perimeter(part.analysis, area), plane_z, op);
  if (crease && is_curved(*crease)) {  // it turns about its curve, not about the chord
    f.hinge = lifted_on_left(*crease);
    f.moving = vertices_off_hinge(part.flat, next, area, f.hinge);
  } else {
    f.moving = vertices_in(part.flat, next, area, axis.from, axis.to);
  }
  const std::optional<double> angle = fold_angle(op, f.spec, f.moving, part.flat, problems);
  if (!angle) return std::nullopt;
  f.spec.angle = *angle;
  f.depth = depth_of(sites.areas, static_cast<std::size_t>(area_index), part.analysis.mesh.vertices.size());
  return f;
}

}  // namespace

std::optional<FoldPlan> plan_folds(const FoldTargets& targets, const std::vector<ShapingOp>& ops, const Part& part,
                                   double plane_z, Problems& problems) {
  FoldPlan plan;
  plan.creases = targets.creases;
  // Once for all the part's folds.
  const VertexNeighbours next = vertex_neighbours(part.flat.triangles, part.flat.vertices.size());
  bool ok = true;
  for (std::size_t i = 0; i < ops.size(); ++i) {
    // Each operation's problems in turn, those of its target first.
    for (const Problem& p : targets.problems[i].list()) problems.add(p);
    std::optional<PlannedFold> f;
    if (targets.areas[i]) {
      // A crease's axis is numbered after the analysis's, one for each crease in turn.
      const auto axis = static_cast<std::size_t>(targets.sites.areas[static_cast<std::size_t>(*targets.areas[i])].axis);
      const Crease* crease = axis >= targets.analysis_axes ? &targets.creases[axis - targets.analysis_axes] : nullptr;
      f = plan_fold(ops[i], *targets.areas[i], targets.sites, part, next, plane_z, crease, problems);
    }
    if (!f) {
      ok = false;
      continue;
    }
    plan.folds.push_back(std::move(*f));
  }
  if (!ok) return std::nullopt;
  // Children before parents (a parent's fold then carries its folded children along),
  // creases among them by where their pieces nest; otherwise in order.
  std::stable_sort(plan.folds.begin(), plan.folds.end(),
                   [](const PlannedFold& x, const PlannedFold& y) { return x.depth > y.depth; });
  return plan;
}

std::optional<FoldPlan> plan_folds(const std::vector<ShapingOp>& ops, const Part& part, double plane_z,
                                   Problems& problems) {
  return plan_folds(pick_fold_targets(ops, part), ops, part, plane_z, problems);
}

}  // namespace orchid

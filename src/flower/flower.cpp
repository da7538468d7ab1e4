// Document -> Flower: the operations' names checked, each component built into a part
// on its own plane (its folds and creases done), then the poses done in order, the
// copies they make added on their own planes.
#include "flower/flower.h"

#include <map>
#include <string>
#include <variant>

#include "flower/column_part.h"
#include "flower/cutout_part.h"
#include "flower/heading.h"
#include "flower/layers.h"
#include "flower/part_names.h"
#include "flower/profile_part.h"
#include "flower/three_stroke_part.h"
#include "flower/work_budget.h"
#include "sculpt/arrange.h"
#include "sculpt/pose.h"

namespace orchid {
namespace {

std::optional<Part> build_part(const Document& doc, const Component& c, const std::vector<ShapingOp>& ops,
                               double plane_z, const BuildLimits& limits, Problems& problems) {
  if (c.surface == SurfaceKind::ThreeStroke)
    return build_three_stroke_part(doc, c, ops, plane_z, limits.fold_stretch, problems);
  if (c.surface == SurfaceKind::Profile) return build_profile_part(doc, c, ops, plane_z, problems);
  if (c.kind == ComponentKind::Column) return build_column_part(doc, c, ops, plane_z, limits, problems);
  return build_cutout_part(doc, c, ops, plane_z, limits, problems);
}

// The flower's parts by id, as the poses find them, and the copies they add.
class PosedParts {
 public:
  PosedParts(Flower& flower, const PartNames& names, const std::vector<double>& planes)
      : flower_(flower), names_(names), planes_(planes) {
    for (std::size_t i = 0; i < flower.parts.size(); ++i) index_[flower.parts[i].id] = i;
  }

  Part& operator[](const std::string& id) { return flower_.parts[index_.at(id)]; }

  // A copy of a part, under its own id, moved onto its own plane.
  void add_copy(Part copy, const std::string& id) {
    const double dz = plane_of(id) - plane_of(copy.id);
    for (Vec3& p : copy.mesh.positions) p.z += dz;
    copy.id = id;
    index_[id] = flower_.parts.size();
    flower_.parts.push_back(std::move(copy));
  }

 private:
  double plane_of(const std::string& id) const { return planes_[names_.index.at(id)]; }

  Flower& flower_;
  const PartNames& names_;
  const std::vector<double>& planes_;
  std::map<std::string, std::size_t> index_;
};

// The poses, in order, on the built parts: rotations about the head, and copies.
bool apply_poses(const std::vector<const Operation*>& all, const PartNames& names, const std::vector<double>& planes,
                 Flower& flower, Problems& problems) {
  PosedParts parts(flower, names, planes);
  bool ok = true;
  for (const Operation* op : all) {
    if (op->shapes()) continue;
    Part& part = parts[op->component];
    if (const auto* rotate = std::get_if<RotateOp>(&op->action)) {
      if (auto r = requested_rotation(*op, *rotate, part, flower.head, problems))
        rotate_part(part, {flower.head.x, flower.head.y, 0}, *r);
      else
        ok = false;
    } else if (const auto* mirror = std::get_if<MirrorOp>(&op->action)) {
      parts.add_copy(mirrored_part(part, flower.head), mirror->as);
    } else if (const auto* arranged = std::get_if<ArrangeOp>(&op->action)) {
      const ArrangeOp& arrange = *arranged;
      std::optional<Arrangement> copies = arrange_parts(*op, arrange, part, parts[arrange.petal], flower.head, problems);
      if (!copies) {
        ok = false;
        continue;
      }
      const std::array<std::string, 3> ids = arrange_copy_ids(*op, arrange);
      parts.add_copy(std::move(copies->left_sepal), ids[0]);
      parts.add_copy(std::move(copies->right_sepal), ids[1]);
      parts.add_copy(std::move(copies->mirrored_petal), ids[2]);
    }
  }
  return ok;
}

}  // namespace

std::optional<Flower> build_flower(const Document& doc, Problems& problems, BuildLimits limits,
                                   const std::vector<Operation>& extra) {
  Flower flower;
  flower.name = doc.name;
  flower.units = doc.units;
  flower.head = doc.head;
  std::vector<const Operation*> all;
  for (const Operation& op : doc.operations) all.push_back(&op);
  for (const Operation& op : extra) all.push_back(&op);
  const auto names = check_names(doc, all, problems);
  if (!names) return std::nullopt;
  if (!within_work_budget(doc, *names, all, limits, problems)) return std::nullopt;  // before any part is built
  const std::vector<double> planes = plane_heights(*names, metres_per_unit(doc.units));
  std::map<std::string, std::vector<ShapingOp>> shaping;  // by component
  for (std::size_t i = 0; i < all.size(); ++i)
    if (all[i]->shapes()) shaping[all[i]->component].push_back({i, all[i]});
  bool ok = true;
  for (std::size_t k = 0; k < doc.components.size(); ++k) {
    const Component& c = doc.components[k];
    auto part = build_part(doc, c, shaping[c.id], planes[k], limits, problems);
    if (!part) {
      ok = false;
      continue;
    }
    set_heading(*part, c, doc.head);
    flower.parts.push_back(std::move(*part));
  }
  if (!ok || !apply_poses(all, *names, planes, flower, problems)) return std::nullopt;
  return flower;
}

}  // namespace orchid

// Up-front estimates of a flower's work against the command's budget.
#include "flower/work_budget.h"

#include <algorithm>
#include <cmath>
#include <map>
#include <string>
#include <variant>

#include "base/quote.h"
#include "cutout/lattice.h"
#include "flower/part_limits.h"
#include "geometry/polyline.h"
#include "surface/labellum.h"
#include "surface/petal.h"

namespace orchid {

WorkEstimate estimate_work(const Component& c) {
  // A three-stroke part's mesh follows its strokes' detail (surface/petal.h): its exact triangle count.
  if (c.surface == SurfaceKind::ThreeStroke) {
    if (c.axis.points.empty() || c.left.points.empty() || c.right.points.empty()) return {};  // refused when read
    return {0, static_cast<double>(petal_triangles(c.axis.points, c.left.points, c.right.points))};
  }
  // The labellum's grid follows its ripple (surface/labellum.h): its exact triangle count.
  if (c.surface == SurfaceKind::Profile) return {0, static_cast<double>(labellum_triangles(c.ripple_count))};
  const std::vector<Vec2>& ring = c.outline.points;
  const double spacing = outline_spacing(c);
  if (ring.size() < 3 || !(spacing > 0) || !std::isfinite(spacing)) return {};  // refused when built
  const double points = perimeter(ring) / spacing;
  const double lattice = estimate_lattice_points(std::fabs(signed_area(ring)), spacing);
  const double flat = points + 2 * lattice;
  // A column's body: the flat mesh with its collar (one more ring of points), front and back.
  return {points, c.surface == SurfaceKind::Inflated ? 2 * (flat + 2 * points) : flat};
}

namespace {

// One budget: the total, and the component whose share is largest, for the message.
struct Tally {
  double total = 0, largest = 0;
  const Component* at = nullptr;
  void add(double n, const Component* c) {
    total += n;
    if (n > largest) largest = n, at = c;
  }
};

bool refuse(const Document& doc, const Tally& t, const char* what, double budget, Problems& problems) {
  if (!(t.total > budget)) return true;
  std::string message = "the document asks for about " + message_number(t.total) + " " + what +
                        ", more than the budget of " + message_number(budget) + " for one command";
  if (t.at) {
    message += " (this component about " + message_number(t.largest) + ")";
    doc.problem(problems, t.at->offset, t.at->id, message);
  } else {
    problems.add({ProblemKind::BadInput, doc.source->path(), 0, 0, "", message});
  }
  return false;
}

// Whether each part's folds and creases keep within the hinge segments one part may
// have (base/budget.h): a fold is one, a crease its line's; refused at the operation
// that goes past it.
bool within_hinge_budget(const PartNames& names, const std::vector<const Operation*>& all, Problems& problems) {
  std::map<std::string, std::size_t> segments;  // by the part's origin
  for (const Operation* op : all) {
    const auto part = names.index.find(op->component);
    if (!op->shapes() || part == names.index.end()) continue;
    const CreaseOp* crease = std::get_if<CreaseOp>(&op->action);
    const std::size_t n = crease && crease->line.size() > 1 ? crease->line.size() - 1 : 1;
    std::size_t& sum = segments[names.parts[part->second].second.source];
    sum += n;
    if (sum > budget::kPartHingeSegments) {
      op->problem(problems, op->offset,
                  "the folds and creases of " + quoted_input(op->component) + " turn about " + std::to_string(sum) +
                      " hinge segments so far, more than the budget of " +
                      std::to_string(budget::kPartHingeSegments) + " for one part (a fold is one, a crease its line's)");
      return false;
    }
  }
  return true;
}

// The length of segment ab inside `box` (Liang and Barsky's clipping).
double length_within(const Box2& box, Vec2 a, Vec2 b) {
  const Vec2 d = b - a;
  double t0 = 0, t1 = 1;
  const double p[4] = {-d.x, d.x, -d.y, d.y}, q[4] = {a.x - box.lo.x, box.hi.x - a.x, a.y - box.lo.y, box.hi.y - a.y};
  for (int k = 0; k < 4; ++k) {
    if (p[k] == 0) {
      if (q[k] < 0) return 0;
      continue;
    }
    const double t = q[k] / p[k];
    if (p[k] < 0) t0 = std::max(t0, t);
    else t1 = std::min(t1, t);
  }
  return t1 > t0 ? (t1 - t0) * length(d) : 0;
}

// The triangles a cutout's creases add to its mesh: their hinges are rows of edges about
// a spacing long (cutout/hinge_cut.h), each point two more triangles; a crease's length
// is counted within the outline's bounds. (A fold's axis is a chord of the part, whose
// points the lattice gives up.)
double hinge_triangles(const Component& c, const CreaseOp& crease) {
  const double spacing = outline_spacing(c);
  if (c.surface != SurfaceKind::Cutout || !(spacing > 0) || !std::isfinite(spacing)) return 0;
  Box2 box;
  for (Vec2 p : c.outline.points) box.add(p);
  double along = 0;
  for (std::size_t k = 0; k + 1 < crease.line.size(); ++k) along += length_within(box, crease.line[k], crease.line[k + 1]);
  return 2 * along / spacing;
}

}  // namespace

bool within_work_budget(const Document& doc, const PartNames& names, const std::vector<const Operation*>& all,
                        const BuildLimits& limits, Problems& problems) {
  if (all.size() > limits.max_operations) {
    const Operation& last = *all.back();
    last.problem(problems, last.offset,
                 "the document and its operations files have " + std::to_string(all.size()) +
                     " operations, more than the budget of " + std::to_string(limits.max_operations) +
                     " for one command");
    return false;
  }
  if (!within_hinge_budget(names, all, problems)) return false;
  bool parts_ok = true;  // each part's own limits first, their messages placed at its detail
  for (const Component& c : doc.components)
    if ((c.surface == SurfaceKind::Cutout || c.surface == SurfaceKind::Inflated) && c.outline.points.size() >= 3)
      parts_ok = limited_spacing(doc, c, limits, problems).has_value() && parts_ok;
  if (!parts_ok) return false;
  std::map<std::string, const Component*> by_id;
  std::map<std::string, WorkEstimate> work;
  for (const Component& c : doc.components) by_id[c.id] = &c, work[c.id] = estimate_work(c);
  for (const Operation* op : all) {  // the hinges' points come before any operation moves them
    const auto part = names.index.find(op->component);
    const CreaseOp* crease = std::get_if<CreaseOp>(&op->action);
    if (!crease || part == names.index.end()) continue;
    const std::string& source = names.parts[part->second].second.source;
    work[source].triangles += hinge_triangles(*by_id[source], *crease);
  }
  std::map<std::string, double> share;  // the triangles each component costs, its copies' and operations' too
  for (const auto& [id, origin] : names.parts)  // every part and copy is built, and written
    share[origin.source] += work[origin.source].triangles;
  for (const Operation* op : all) {  // each moves every vertex of its part again
    const auto part = names.index.find(op->component);
    if (part == names.index.end()) continue;
    const std::string& source = names.parts[part->second].second.source;
    share[source] += (op->shapes() && limits.fold_stretch ? 3 : 1) * work[source].triangles;
  }
  Tally points, triangles;
  for (const Component& c : doc.components) points.add(work[c.id].points, &c), triangles.add(share[c.id], &c);
  return refuse(doc, points, "outline points", limits.max_points, problems) &&
         refuse(doc, triangles, "triangles", limits.max_triangles, problems);
}

}  // namespace orchid

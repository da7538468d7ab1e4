// Document -> Flower: preprocess each outline, cut its surface, lay it on its layer and
// snap it to the head.
#include "flower/flower.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <map>
#include <set>
#include <variant>

#include "cutout/cutout_surface.h"
#include "cutout/lattice.h"
#include "cgal/ring_is_simple.h"
#include "geometry/mesh_normals.h"
#include "geometry/polyline.h"
#include "preprocess/outline.h"
#include "flower/pose.h"
#include "sculpt/fold.h"
#include "surface/column.h"
#include "surface/labellum.h"
#include "surface/petal.h"
#include "sculpt/snap.h"

namespace orchid {
namespace {


// A count in full while it fits, as "20000000" reads better than "2e+07".
std::string count_text(double n) {
  char buf[48];
  std::snprintf(buf, sizeof buf, n < 1e15 ? "%.0f" : "%.3g", n);
  return buf;
}

Color default_color(ComponentKind kind) {
  // Linear RGB of pale tepal colours, and off-white paper for a plain cutout.
  switch (kind) {
    case ComponentKind::Sepal: return {0.87, 0.74, 0.82};
    case ComponentKind::Petal: return {0.90, 0.78, 0.86};
    case ComponentKind::Labellum: return {0.70, 0.20, 0.40};
    case ComponentKind::Column: return {0.92, 0.90, 0.80};
    case ComponentKind::Cutout: return {0.90, 0.88, 0.83};
  }
  return {1, 1, 1};
}

// Moves a mesh across the canvas: a snap (sculpture paper section 8.3).
void translate(Mesh3& mesh, Vec2 t) {
  for (Vec3& p : mesh.positions) p = {p.x + t.x, p.y + t.y, p.z};
}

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

struct PlannedFold {
  std::size_t op_index;
  const Operation* op;
  FoldSpec spec;
  std::vector<char> moving;
  int area;
  int depth;  // ancestors of the area: children fold first
  int axis = -1;
};

double worst_stretch(const FlatMesh& flat, const std::vector<Vec3>& positions) {
  double worst = 0;
  for (const Triangle& t : flat.triangles)
    for (int k = 0; k < 3; ++k) {
      const std::uint32_t a = t[k], b = t[(k + 1) % 3];
      const double flat_len = distance(flat.vertices[a], flat.vertices[b]);
      if (flat_len > 0) worst = std::max(worst, std::fabs(length(positions[b] - positions[a]) / flat_len - 1));
    }
  return worst;
}

// Which vertices of the level-of-detail mesh an area holds: flooded from the ring
// vertices of its stretch of the ring through the mesh's edges, never across the axis
// (the segment `from` -> `to`), so it costs O(the area's vertices) and needs no point in
// polygon. Vertices on the axis itself stay put however they are counted.
using Neighbours = std::vector<std::vector<std::uint32_t>>;

Neighbours neighbours_of(const FlatMesh& flat) {
  Neighbours next(flat.vertices.size());
  for (const Triangle& t : flat.triangles)
    for (int k = 0; k < 3; ++k) next[t[k]].push_back(t[(k + 1) % 3]), next[t[(k + 1) % 3]].push_back(t[k]);
  return next;
}

std::vector<char> vertices_in(const FlatMesh& flat, const Neighbours& next, const FoldableArea& area, Vec2 from, Vec2 to) {
  std::vector<char> in(flat.vertices.size(), area.whole ? 1 : 0);
  if (area.whole) return in;
  auto crosses_axis = [&](Vec2 p, Vec2 q) {
    const double d1 = cross(to - from, p - from), d2 = cross(to - from, q - from);
    const double d3 = cross(q - p, from - p), d4 = cross(q - p, to - p);
    return ((d1 > 0 && d2 < 0) || (d1 < 0 && d2 > 0)) && ((d3 > 0 && d4 < 0) || (d3 < 0 && d4 > 0));
  };
  std::vector<std::uint32_t> stack;
  for (std::uint32_t i = 0; i < flat.boundary_count; ++i) {
    if (!area_holds_ring_vertex(area, i, flat.boundary_count)) continue;
    in[i] = 1;
    // The axis's own ends touch both sides: the flood does not start from them.
    if (area.polygon.empty() && (i == area.ring_begin || i == area.ring_end)) continue;
    stack.push_back(i);
  }
  while (!stack.empty()) {
    const std::uint32_t v = stack.back();
    stack.pop_back();
    for (std::uint32_t w : next[v]) {
      if (in[w] || crosses_axis(flat.vertices[v], flat.vertices[w])) continue;
      // Nor does it pass through a vertex on the axis line between its ends.
      const Vec2 q = flat.vertices[w];
      if (std::fabs(cross(to - from, q - from)) <= 1e-12 * dot(to - from, to - from) &&
          dot(q - from, to - from) >= 0 && dot(q - to, from - to) >= 0) {
        in[w] = 1;
        continue;
      }
      // A ring vertex outside the area's stretch is on the other side.
      if (w < flat.boundary_count && !area_holds_ring_vertex(area, w, flat.boundary_count)) continue;
      in[w] = 1;
      stack.push_back(w);
    }
  }
  return in;
}

// A crease (section 9, the user study's first request): the straight line must cut the
// outline in two; the piece holding `side` is a new foldable area about a crease axis.
bool plan_crease(const Operation& op, const CreaseOp& crease, Part& part, Problems& problems, int& area_index) {
  const std::vector<Vec2>& ring = part.analysis.mesh.vertices;
  const std::size_t n = ring.size();
  Box2 box;
  for (Vec2 p : ring) box.add(p);
  const double eps = 1e-7 * length(box.size());
  const Vec2 a = crease.line[0], b = crease.line[1];
  struct Hit { std::size_t edge; double t; Vec2 p; };
  std::vector<Hit> hits;
  for (std::size_t i = 0; i < n; ++i) {
    const Vec2 p = ring[i], q = ring[(i + 1) % n];
    const double den = cross(b - a, q - p);
    if (den == 0) continue;
    const double t = cross(p - a, q - p) / den, u = cross(p - a, b - a) / den;
    if (t < 0 || t > 1 || u < 0 || u > 1) continue;
    const Hit h{i, t, p + (q - p) * u};
    // A line through a ring vertex meets both its edges: one crossing.
    if (std::any_of(hits.begin(), hits.end(), [&](const Hit& o) { return distance(o.p, h.p) <= eps; })) continue;
    hits.push_back(h);
  }
  auto refuse = [&](std::size_t at, const std::string& why) {
    op.problem(problems, at, why);
    return false;
  };
  const std::string how = "; draw it from outside the part, across it, to outside again";
  if (hits.size() != 2)
    return refuse(crease.line_offset, "the crease does not cut the outline in two (it crosses the outline " +
                                      std::to_string(hits.size()) + " times" + how + ")");
  std::sort(hits.begin(), hits.end(), [](const Hit& x, const Hit& y) { return x.t < y.t; });
  if (distance(hits[0].p, hits[1].p) <= eps || !point_in_ring(ring, (hits[0].p + hits[1].p) * 0.5))
    return refuse(crease.line_offset, "the crease runs outside the part between the places it crosses the outline" + how);
  if (!point_in_ring(ring, crease.side)) return refuse(crease.side_offset, "the \"side\" to lift is outside the outline");
  if (std::fabs(cross(b - a, crease.side - a)) <= 1e-9 * length(b - a) * length(b - a))
    return refuse(crease.side_offset, "the \"side\" to lift lies on the crease line");
  // The two pieces: from one hit round the ring to the other, closed by the crease.
  FoldAxis axis;
  axis.kind = FoldAxis::Kind::Crease;
  axis.from = hits[0].p, axis.to = hits[1].p;
  std::vector<FoldableArea> pieces;
  for (int side = 0; side < 2; ++side) {
    const Hit& h0 = hits[static_cast<std::size_t>(side)];
    const Hit& h1 = hits[static_cast<std::size_t>(1 - side)];
    FoldableArea area;
    area.ring_begin = static_cast<std::uint32_t>((h0.edge + 1) % n);
    area.ring_end = static_cast<std::uint32_t>(h1.edge);
    area.polygon.push_back(h0.p);
    for (std::size_t i = (h0.edge + 1) % n;; i = (i + 1) % n) {
      area.polygon.push_back(ring[i]);
      if (i == h1.edge) break;
    }
    area.polygon.push_back(h1.p);
    area.area = signed_area(area.polygon);
    if (!(area.area > eps * length(box.size()))) return refuse(crease.line_offset, "the crease cuts off no part of the outline" + how);
    pieces.push_back(std::move(area));
  }
  part.analysis.axes.push_back(axis);
  const int axis_index = static_cast<int>(part.analysis.axes.size() - 1);
  for (FoldableArea& piece : pieces) {
    piece.axis = axis_index;
    part.analysis.areas.push_back(std::move(piece));
    if (point_in_ring(part.analysis.areas.back().polygon, crease.side)) area_index = static_cast<int>(part.analysis.areas.size() - 1);
  }
  return area_index >= 0;
}

// How deep an area nests among all the part's areas, the analysis's and the creases'
// pieces alike (each a stretch of the ring): the number of larger areas whose stretch
// holds its stretch. Deeper areas fold first, so whatever holds them carries them.
int depth_of(const FoldAnalysis& a, const FoldableArea& area) {
  const std::size_t n = a.mesh.vertices.size();
  auto inside = [&](const FoldableArea& x, const FoldableArea& y) {  // x's stretch within y's
    if (y.whole) return true;
    if (x.whole) return false;
    return area_holds_ring_vertex(y, x.ring_begin, n) && area_holds_ring_vertex(y, x.ring_end, n) &&
           (x.ring_begin + n - y.ring_begin) % n <= (x.ring_end + n - y.ring_begin) % n;
  };
  int depth = 0;
  for (const FoldableArea& other : a.areas)
    if (&other != &area && other.area > area.area && inside(area, other)) ++depth;
  return depth;
}

bool apply_operations(const std::vector<std::pair<std::size_t, const Operation*>>& ops, Part& part, double plane_z,
                      Problems& problems, bool fold_stretch) {
  std::vector<PlannedFold> plan;
  const std::vector<Vec2>& ring = part.analysis.mesh.vertices;
  const Neighbours next = neighbours_of(part.flat);  // once for all the part's folds
  bool ok = true;
  for (const auto& [index, op] : ops) {
    PlannedFold f{index, op, {}, {}, -1, 0};
    const FoldOp* fold = std::get_if<FoldOp>(&op->action);
    if (fold) {
      if (!point_in_ring(ring, fold->at)) {
        char where[96];
        std::snprintf(where, sizeof where, "(%.6g, %.6g)", fold->at.x, fold->at.y);
        op->problem(problems, fold->at_offset, std::string("\"at\" ") + where + " is outside the outline of '" + part.id + "'");
        ok = false;
        continue;
      }
      f.area = pick_area(part.analysis, fold->at);
      if (f.area < 0) {
        op->problem(problems, fold->at_offset, "no foldable area holds \"at\" (it is on an axis)");
        ok = false;
        continue;
      }
    } else if (!plan_crease(*op, std::get<CreaseOp>(op->action), part, problems, f.area)) {
      ok = false;
      continue;
    }
    const FoldableArea& area = part.analysis.areas[static_cast<std::size_t>(f.area)];
    const FoldAxis& axis = part.analysis.axes[static_cast<std::size_t>(area.axis)];
    Vec2 dir = axis.to - axis.from;
    dir = dir * (1 / length(dir));
    f.spec.origin = axis.from;
    f.spec.direction = dir;
    f.spec.normal = {-dir.y, dir.x};
    // The side that moves is the area's: its point farthest from the axis line says which
    // (not the picked point, which may lie on the axis).
    double farthest = 0;
    for (Vec2 p : area_perimeter(part.analysis, area)) {
      const double d = dot(p - axis.from, f.spec.normal);
      if (std::fabs(d) > std::fabs(farthest)) farthest = d;
    }
    if (farthest < 0) f.spec.normal = f.spec.normal * -1;
    f.spec.plane_z = plane_z;
    f.spec.law = fold ? fold->law : FoldLaw::Linear;
    // A crease is a hinge: the paper turns about it as a whole (rigidity 1).
    f.spec.arc = fold ? fold->arc : 0.5;
    f.spec.rigidity = fold ? fold->rigidity : 1.0;
    f.moving = vertices_in(part.flat, next, area, axis.from, axis.to);
    const std::optional<double> angle = fold ? fold->angle : std::get<CreaseOp>(op->action).angle;
    if (angle) {
      f.spec.angle = *angle * M_PI / 180;
    } else {
      double dmax = 0;
      for (std::size_t i = 0; i < f.moving.size(); ++i)
        if (f.moving[i]) dmax = std::max(dmax, std::fabs(dot(part.flat.vertices[i] - f.spec.origin, f.spec.normal)));
      const std::optional<double> dragged = angle_from_drag(f.spec, fold->at, *fold->drag, dmax);
      if (!dragged) {
        op->problem(problems, fold->drag_offset, "a drag away from the fold axis cannot fold the area: drag toward it");
        ok = false;
        continue;
      }
      f.spec.angle = *dragged;
    }
    f.depth = depth_of(part.analysis, area);
    f.axis = area.axis;
    plan.push_back(std::move(f));
  }
  if (!ok) return false;
  // Children before parents (a parent's fold then carries its folded children along),
  // creases among them by where their pieces nest; otherwise in order.
  std::stable_sort(plan.begin(), plan.end(), [](const PlannedFold& x, const PlannedFold& y) { return x.depth > y.depth; });
  std::vector<Vec3> flat3;  // the unfolded sheet, for the stretch figures
  if (fold_stretch)
    for (Vec2 p : part.flat.vertices) flat3.push_back({p.x, p.y, plane_z});
  // Where each vertex hangs from: itself, until a fold moves it; then the foot of its
  // flat position on that fold's axis, so that a later (parent) fold carries the folded
  // child as a whole from its hinge instead of bending it again.
  // Two folds about one axis compound, so a vertex hangs from its anchor only for folds
  // about other axes.
  std::vector<Vec2> anchors = part.flat.vertices;
  std::vector<int> anchor_axis(anchors.size(), -1);
  for (const PlannedFold& f : plan) {
    std::vector<Vec2> hang(anchors.size());
    for (std::size_t i = 0; i < anchors.size(); ++i)
      hang[i] = anchor_axis[i] >= 0 && anchor_axis[i] != f.axis ? anchors[i] : part.flat.vertices[i];
    apply_fold(f.spec, hang, f.moving, part.mesh.positions, &part.flat.vertices);
    for (std::size_t i = 0; i < anchors.size(); ++i)
      if (f.moving[i] && anchor_axis[i] != f.axis) {
        const Vec2 p = part.flat.vertices[i];
        anchors[i] = p - f.spec.normal * dot(p - f.spec.origin, f.spec.normal);
        anchor_axis[i] = f.axis;
      }
    FoldRecord record;
    record.operation = f.op_index;
    record.crease = std::holds_alternative<CreaseOp>(f.op->action);
    record.area = f.area;
    record.angle_degrees = f.spec.angle * 180 / M_PI;
    for (FoldLaw law : {FoldLaw::Linear, FoldLaw::Isometric}) {
      if (!fold_stretch) break;
      FoldSpec alone = f.spec;
      alone.law = law;
      std::vector<Vec3> once = flat3;
      apply_fold(alone, part.flat.vertices, f.moving, once, &part.flat.vertices);
      (law == FoldLaw::Linear ? record.stretch_linear : record.stretch_isometric) = worst_stretch(part.flat, once);
    }
    part.folds.push_back(record);
  }
  return true;
}

// A part's identity and look, whatever its surface.
Part new_part(const Component& c, SurfaceKind surface) {
  Part part;
  part.id = c.id;
  part.kind = c.kind;
  part.surface = surface;
  part.layer = c.layer;
  part.material = c.material;
  if (!c.material.color_given) part.material.color = default_color(c.kind);
  return part;
}

// A three-stroke petal or sepal (orchid paper section 3.3): a B-spline surface whose
// flat layout folds as a cutout does; the modifiers' warp is carried by the folds, as
// each vertex's offset from its flat position turns with the sheet.
std::optional<Part> build_three_stroke_part(const Document& doc, const Component& c, Problems& problems,
                                            const std::vector<std::pair<std::size_t, const Operation*>>& ops,
                                            double plane_z, bool fold_stretch) {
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
  if (!ops.empty()) {
    if (!apply_operations(ops, part, plane_z, problems, fold_stretch)) return std::nullopt;
    recompute_normals(part.mesh);
  }
  if (c.snap) {
    translate(part.mesh, snap_translation(petal.outline, doc.head));
  }
  return part;
}

// A labellum built from its profile (orchid paper section 3.4): not flat, so it takes
// poses, not folds (DESIGN.md section 3).
std::optional<Part> build_profile_part(const Document& doc, const Component& c, Problems& problems,
                                       const std::vector<std::pair<std::size_t, const Operation*>>& ops, double plane_z) {
  if (!ops.empty()) {
    ops[0].second->problem(problems, ops[0].second->offset,
                           "a labellum built from its profile is not flat and cannot be folded (draw it as an "
                           "\"outline\" to fold it into shape)");
    return std::nullopt;
  }
  double ymin = INFINITY, ymax = -INFINITY;
  for (Vec2 p : c.profile.points) ymin = std::min(ymin, p.y), ymax = std::max(ymax, p.y);
  if (!(ymax - ymin > 0)) {
    doc.problem(problems, c.profile.offset, c.id, "the profile has no height: draw the labellum's outline seen from the front");
    return std::nullopt;
  }
  Part part = new_part(c, SurfaceKind::Profile);
  part.mesh = build_labellum(c.profile.points, c.ripple_height, c.ripple_count);
  for (Vec3& p : part.mesh.positions) p.z += plane_z;
  if (c.snap) {
    // The profile closed across its top bounds the labellum seen from the front: its
    // point nearest the head goes onto the head (nothing moves when the head is inside).
    translate(part.mesh, snap_translation(c.profile.points, doc.head));
  }
  return part;
}

std::optional<Part> build_part(const Document& doc, const Component& c, Problems& problems, const BuildLimits& limits,
                               const std::vector<std::pair<std::size_t, const Operation*>>& ops, double plane_z) {
  if (c.surface == SurfaceKind::ThreeStroke) return build_three_stroke_part(doc, c, problems, ops, plane_z, limits.fold_stretch);
  if (c.surface == SurfaceKind::Profile) return build_profile_part(doc, c, problems, ops, plane_z);
  auto fail = [&](std::size_t offset, std::string message) {
    doc.problem(problems, offset, c.id, std::move(message));
    return std::nullopt;
  };
  const std::vector<Vec2>& input = c.outline.points;
  if (input.size() < 3) return fail(c.outline.offset, "an outline needs at least 3 distinct points");

  // glTF stores float32 positions: a part must be large enough, against its distance
  // from the origin, to keep a thousand distinct steps across it.
  const double mpu = metres_per_unit(doc.units);
  Box2 box;
  for (Vec2 p : input) box.add(p);
  const double size = length(box.size()) * mpu;
  const double reach = (std::max({std::fabs(box.lo.x), std::fabs(box.lo.y), std::fabs(box.hi.x), std::fabs(box.hi.y)}) +
                        std::max(std::fabs(doc.head.x), std::fabs(doc.head.y))) * mpu;
  if (size > 0 && size < 1e-6)  // size 0 (all points equal) is reported below as too few points
    return fail(c.outline.offset, "the outline is smaller than a micrometre (" + message_number(size) + " m across)");
  if (size < 1e-4 * reach)
    return fail(c.outline.offset, "the outline is " + message_number(size) + " m across but " + message_number(reach) +
                                      " m from the origin: too small to keep its shape in glTF's float positions");

  double wanted = c.detail ? *c.detail : default_spacing(input);
  if (!(wanted > 0)) wanted = 1;  // no length: prepare_outline says why
  const std::size_t detail_at = c.detail ? c.detail_offset : c.outline.offset;
  const double spacing = effective_spacing(input, wanted);
  const double outline_points = perimeter(input) / spacing;  // 0 / 0 only for a single point, refused below
  if (outline_points > limits.max_outline_points)
    return fail(detail_at, "a detail of " + message_number(spacing) + " would put " + count_text(outline_points) +
                               " points on the outline, more than the limit of " +
                               count_text(limits.max_outline_points));
  const double surface_points = estimate_lattice_points(signed_area(input), spacing);
  if (surface_points > limits.max_surface_points)
    return fail(detail_at, "a detail of " + message_number(spacing) + " would put about " + count_text(surface_points) +
                               " points inside the outline, more than the limit of " +
                               count_text(limits.max_surface_points));

  auto prepared = prepare_outline(input, spacing);
  if (auto* problem = std::get_if<OutlineProblem>(&prepared)) {
    const std::size_t at = problem->point < c.outline.point_offsets.size() ? c.outline.point_offsets[problem->point]
                                                                            : c.outline.offset;
    return fail(problem->kind == OutlineProblem::Kind::SelfCrossing ? at : c.outline.offset, problem->message);
  }
  const PreparedOutline& outline = std::get<PreparedOutline>(prepared);

  Part part = new_part(c, SurfaceKind::Cutout);
  if (c.kind == ComponentKind::Column) {
    // A closed body, not a sheet: it takes poses, not folds (DESIGN.md section 3).
    if (!ops.empty()) {
      ops[0].second->problem(problems, ops[0].second->offset,
                             "a column is a body inflated from its outline, not a flat sheet, and cannot be folded");
      return std::nullopt;
    }
    part.surface = SurfaceKind::Inflated;
    part.mesh = build_column(column_layout(outline.ring, outline.spacing), analyze_folds(outline.ring, doc.head), plane_z);
    if (c.snap) translate(part.mesh, snap_translation(outline.ring, doc.head));
    return part;
  }
  part.flat = build_cutout_surface(outline.ring, outline.spacing);
  part.analysis = analyze_folds(outline.ring, doc.head);
  part.mesh = lay_flat(part.flat, plane_z);
  if (!ops.empty()) {
    if (!apply_operations(ops, part, plane_z, problems, limits.fold_stretch)) return std::nullopt;
    recompute_normals(part.mesh);
  }
  if (c.snap) {
    translate(part.mesh, snap_translation(outline.ring, doc.head));
  }
  return part;
}

// Where each part comes from: a component of the document, or a copy made by a mirror
// or an arrange.
struct Origin {
  std::string source;           // the component the part was built from
  const Operation* made_by = nullptr;
  int layer = 0;
};

// The parts in the order they appear, with their index by id.
struct PartNames {
  std::vector<std::pair<std::string, Origin>> parts;
  std::map<std::string, std::size_t> index;
};

// "'a', 'b', 'c'", at most a dozen of them.
std::string some_ids(const PartNames& names) {
  std::string ids;
  const std::size_t shown = std::min<std::size_t>(names.parts.size(), 12);
  for (std::size_t i = 0; i < shown; ++i) ids += (i ? ", '" : "'") + names.parts[i].first + "'";
  if (names.parts.size() > shown) ids += " and " + std::to_string(names.parts.size() - shown) + " more";
  return ids;
}

// Checks every operation's names in order, as the copies appear: each names a part that
// exists by then, a copy's id is new and valid, and folds and creases (which shape a
// flat layout) name a component of the document not yet copied. A flower has at most
// kMaxParts parts, copies included. nullopt if any problem.
std::optional<PartNames> check_names(const Document& doc, const std::vector<const Operation*>& all, Problems& problems) {
  PartNames names;
  for (const Component& c : doc.components) {
    names.index[c.id] = names.parts.size();
    names.parts.push_back({c.id, Origin{c.id, nullptr, c.layer}});
  }
  auto find = [&](const std::string& id) -> Origin* {
    auto it = names.index.find(id);
    return it == names.index.end() ? nullptr : &names.parts[it->second].second;
  };
  std::set<std::string> copied;  // sources of copies so far
  bool ok = true;
  auto refuse = [&](const Operation& op, std::size_t at, const std::string& message) {
    op.problem(problems, at, message);
    ok = false;
  };
  auto known = [&](const Operation& op, const std::string& id, std::size_t at) -> Origin* {
    if (Origin* o = find(id)) return o;
    const bool copies = names.parts.size() > doc.components.size();
    refuse(op, at, "no component " + std::string(copies ? "or copy " : "") + "'" + id + "' " +
                       (copies ? "by this operation (there are " : "in the document (it has ") + some_ids(names) + ")");
    return nullptr;
  };
  // `why` says where the copy's id comes from, for an arrange, which names its own.
  auto make = [&](const Operation& op, const std::string& id, std::size_t at, const Origin& source, const std::string& why) {
    if (find(id)) return refuse(op, at, why + "there is already a component '" + id + "'");
    if (!is_component_id(id)) return refuse(op, at, why + "'" + id + "' is longer than an id may be (64 characters): shorten the part's id");
    if (names.parts.size() >= kMaxParts)
      return refuse(op, at, "a flower has at most " + std::to_string(kMaxParts) + " parts, copies included");
    copied.insert(source.source);
    names.index[id] = names.parts.size();
    names.parts.push_back({id, Origin{source.source, &op, source.layer}});
  };
  for (const Operation* op : all) {
    Origin* subject = known(*op, op->component, op->component_offset);
    if (!subject) continue;
    if (op->shapes()) {
      if (subject->made_by)
        refuse(*op, op->component_offset,
               "'" + op->component + "' is a copy of '" + subject->source + "': fold or crease '" + subject->source +
                   "' before it is copied, and the copy has the fold too");
      else if (copied.count(op->component))
        refuse(*op, op->component_offset,
               "'" + op->component + "' was copied by an earlier mirror or arrange: list its folds and creases "
               "before that, so the copies have them too");
    } else if (const auto* mirror = std::get_if<MirrorOp>(&op->action)) {
      const Origin source = *subject;
      make(*op, mirror->as, mirror->as_offset, source, "");
    } else if (const auto* arrange = std::get_if<ArrangeOp>(&op->action)) {
      const Origin sepal = *subject;
      Origin* petal = known(*op, arrange->petal, arrange->petal_offset);
      if (!petal) continue;
      if (arrange->petal == op->component) {
        refuse(*op, arrange->petal_offset, "an arrange places a sepal and a petal: name two different parts");
        continue;
      }
      const Origin petal_origin = *petal;
      const std::string why = "an arrange names its copies '" + op->component + "-left', '" + op->component +
                              "-right' and '" + arrange->petal + "-mirror', but ";
      make(*op, op->component + "-left", op->component_offset, sepal, why);
      make(*op, op->component + "-right", op->component_offset, sepal, why);
      make(*op, arrange->petal + "-mirror", arrange->petal_offset, petal_origin, why);
    }
  }
  if (!ok) return std::nullopt;
  return names;
}

// Each part's plane: its layer's, and within a layer the parts in the order they appear,
// a fraction of the gap apart, so that no two flat parts share a plane (onion skin,
// sculpture paper section 8.2, with no z-fighting where they overlap).
std::vector<double> plane_heights(const PartNames& names, double metres_per_unit) {
  std::map<int, std::size_t> count, seen;
  for (const auto& part : names.parts) ++count[part.second.layer];
  std::vector<double> z;
  for (const auto& part : names.parts) {
    const int layer = part.second.layer;
    const double rank = static_cast<double>(seen[layer]++) / static_cast<double>(count[layer]);
    z.push_back((layer + rank) * kLayerGapMetres / metres_per_unit);
  }
  return z;
}

// Where a part points from the head, for the poses: a three-stroke part along its axis
// stroke, any other from the head toward the mean of its vertices (none when that is
// within kCentred of its reach of the head: a disc on the head points nowhere, whatever
// its lattice's rounding says). The line across it in the flower's face
// (heading x view axis, so that a positive pitch lifts it toward the viewer) goes with it.
constexpr double kCentred = 0.02;

void set_heading(Part& part, const Component& c, Vec2 head) {
  Vec2 d;
  if (c.surface == SurfaceKind::ThreeStroke) {
    d = c.axis.points.back() - c.axis.points.front();
  } else {
    double reach = 0;
    for (const Vec3& p : part.mesh.positions) reach = std::max(reach, distance(Vec2{p.x, p.y}, head));
    d = part_direction(part, head);
    if (!(length(d) > kCentred * reach)) d = {0, 0};
  }
  if (!(length(d) > 0)) return;
  part.heading = normalized(Vec3{d.x, d.y, 0});
  part.across = normalized(cross(part.heading, Vec3{0, 0, 1}));
}

// The poses, in order, on the built parts: rotations about the head, and copies.
bool apply_poses(const std::vector<const Operation*>& all, const PartNames& names, const std::vector<double>& planes,
                 Flower& flower, Problems& problems) {
  const Vec3 pivot{flower.head.x, flower.head.y, 0};
  std::map<std::string, std::size_t> index;
  for (std::size_t i = 0; i < flower.parts.size(); ++i) index[flower.parts[i].id] = i;
  auto plane_of = [&](const std::string& id) { return planes[names.index.at(id)]; };
  // A copy of a part, under its own id, moved onto its own plane.
  auto add_copy = [&](Part copy, const std::string& id) {
    const double dz = plane_of(id) - plane_of(copy.id);
    for (Vec3& p : copy.mesh.positions) p.z += dz;
    copy.id = id;
    index[id] = flower.parts.size();
    flower.parts.push_back(std::move(copy));
  };
  // Points the part at `degrees` from the canvas's +y, counter-clockwise; false if it
  // has no heading.
  auto yaw_to = [&](Part& part, double degrees) {
    if (length(part.heading) == 0) return false;
    const double now = std::atan2(-part.heading.x, part.heading.y) * 180 / M_PI;
    rotate_part(part, pivot, axis_rotation({0, 0, 1}, (degrees - now) * M_PI / 180));
    return true;
  };
  auto centred = [&](const Operation& op, const Part& part, const char* what) {
    op.problem(problems, op.offset, "'" + part.id + "' is centred on the head, so it has no direction to " + what);
    return false;
  };
  bool ok = true;
  for (const Operation* op : all) {
    if (op->shapes()) continue;
    const std::size_t i = index.at(op->component);
    if (const auto* rotate = std::get_if<RotateOp>(&op->action)) {
      Part& part = flower.parts[i];
      if (rotate->trackball) {
        double reach = 0;
        for (const Vec3& p : part.mesh.positions) reach = std::max(reach, length(p - pivot));
        const auto& [from, to] = *rotate->trackball;
        rotate_part(part, pivot, trackball_rotation(from - flower.head, to - flower.head, reach));
      } else if (auto r = yaw_pitch_rotation(part.across, rotate->yaw, rotate->pitch)) {
        rotate_part(part, pivot, *r);
      } else {
        ok = centred(*op, part, "tip it in: use a \"trackball\"");
      }
    } else if (const auto* mirror = std::get_if<MirrorOp>(&op->action)) {
      add_copy(mirrored_part(flower.parts[i], flower.head), mirror->as);
    } else {
      const ArrangeOp& arrange = std::get<ArrangeOp>(op->action);
      // The dorsal sepal points up and the lateral sepals stand their angle from it on
      // either side, the right one the mirror of the left; the petal turns to its angle
      // on the side it was drawn, and its mirror takes the other.
      Part& petal_part = flower.parts[index.at(arrange.petal)];
      const double side = petal_part.heading.x > 0 ? -1 : 1;
      if (!yaw_to(flower.parts[i], 0)) {
        ok = centred(*op, flower.parts[i], "point up as the dorsal sepal");
        continue;
      }
      if (!yaw_to(petal_part, side * arrange.petal_angle)) {
        ok = centred(*op, petal_part, "stand at the petals' angle");
        continue;
      }
      Part lateral = flower.parts[i];
      yaw_to(lateral, arrange.sepal_angle);
      Part right = mirrored_part(lateral, flower.head);
      Part petal_mirror = mirrored_part(flower.parts[index.at(arrange.petal)], flower.head);
      add_copy(std::move(lateral), op->component + "-left");
      add_copy(std::move(right), op->component + "-right");
      add_copy(std::move(petal_mirror), arrange.petal + "-mirror");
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
  const std::vector<double> planes = plane_heights(*names, metres_per_unit(doc.units));
  std::map<std::string, std::vector<std::pair<std::size_t, const Operation*>>> shaping;  // by component
  for (std::size_t i = 0; i < all.size(); ++i)
    if (all[i]->shapes()) shaping[all[i]->component].push_back({i, all[i]});
  bool ok = true;
  for (std::size_t k = 0; k < doc.components.size(); ++k) {
    const Component& c = doc.components[k];
    auto part = build_part(doc, c, problems, limits, shaping[c.id], planes[k]);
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

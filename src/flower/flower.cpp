// Document -> Flower: preprocess each outline, cut its surface, lay it on its layer and
// snap it to the head.
#include "flower/flower.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <variant>

#include "cutout/cutout_surface.h"
#include "cutout/lattice.h"
#include "geometry/polyline.h"
#include "preprocess/outline.h"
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

std::optional<Part> build_part(const Document& doc, const Component& c, Problems& problems, const BuildLimits& limits) {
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

  Part part;
  part.id = c.id;
  part.kind = c.kind;
  part.layer = c.layer;
  part.material = c.material;
  if (!c.material.color_given) part.material.color = default_color(c.kind);
  part.flat = build_cutout_surface(outline.ring, outline.spacing);
  part.analysis = analyze_folds(outline.ring, doc.head);
  part.mesh = lay_flat(part.flat, c.layer * kLayerGapMetres / metres_per_unit(doc.units));
  if (c.snap) {
    const Vec2 t = snap_translation(outline.ring, doc.head);
    for (Vec3& p : part.mesh.positions) p = {p.x + t.x, p.y + t.y, p.z};
  }
  return part;
}

}  // namespace

std::optional<Flower> build_flower(const Document& doc, Problems& problems, BuildLimits limits) {
  Flower flower;
  flower.name = doc.name;
  flower.units = doc.units;
  flower.head = doc.head;
  bool ok = true;
  for (const Component& c : doc.components) {
    auto part = build_part(doc, c, problems, limits);
    if (!part) {
      ok = false;
      continue;
    }
    flower.parts.push_back(std::move(*part));
  }
  if (!ok) return std::nullopt;
  return flower;
}

}  // namespace orchid

// Float32 reach and point-count limits of a part's outline.
#include "flower/part_limits.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <string>

#include "cutout/lattice.h"
#include "geometry/polyline.h"
#include "preprocess/outline.h"

namespace orchid {
namespace {

// A count in full while it fits, as "20000000" reads better than "2e+07".
std::string count_text(double n) {
  char buf[48];
  std::snprintf(buf, sizeof buf, n < 1e15 ? "%.0f" : "%.3g", n);
  return buf;
}

// glTF stores float32 positions: a part must be large enough, against its distance
// from the origin, to keep a thousand distinct steps across it.
bool keeps_float_shape(const Document& doc, const Component& c, Problems& problems) {
  const std::vector<Vec2>& input = c.outline.points;
  const double mpu = metres_per_unit(doc.units);
  Box2 box;
  for (Vec2 p : input) box.add(p);
  const double size = length(box.size()) * mpu;
  const double reach = (std::max({std::fabs(box.lo.x), std::fabs(box.lo.y), std::fabs(box.hi.x), std::fabs(box.hi.y)}) +
                        std::max(std::fabs(doc.head.x), std::fabs(doc.head.y))) * mpu;
  if (size > 0 && size < 1e-6) {  // size 0 (all points equal) is reported later as too few points
    doc.problem(problems, c.outline.offset, c.id, "the outline is smaller than a micrometre (" + message_number(size) + " m across)");
    return false;
  }
  if (size < 1e-4 * reach) {
    doc.problem(problems, c.outline.offset, c.id,
                "the outline is " + message_number(size) + " m across but " + message_number(reach) +
                    " m from the origin: too small to keep its shape in glTF's float positions");
    return false;
  }
  return true;
}

}  // namespace

double outline_spacing(const Component& c) {
  const std::vector<Vec2>& input = c.outline.points;
  // A sliver's root of the area / 12 is far finer than its length: keep the default to
  // at most kDefaultOutlinePoints points (a sliver of 20 x 1e-7 asked for 480000).
  double wanted = c.detail ? *c.detail : std::max(default_spacing(input), drawn_perimeter(input) / budget::kDefaultOutlinePoints);
  if (!(wanted > 0)) wanted = 1;  // no length: prepare_outline says why
  return effective_spacing(input, wanted);
}

std::optional<double> limited_spacing(const Document& doc, const Component& c, const BuildLimits& limits,
                                      Problems& problems) {
  if (!keeps_float_shape(doc, c, problems)) return std::nullopt;
  const std::vector<Vec2>& input = c.outline.points;
  const std::size_t detail_at = c.detail ? c.detail_offset : c.outline.offset;
  const double spacing = outline_spacing(c);
  auto refuse = [&](const std::string& message) {
    doc.problem(problems, detail_at, c.id, message);
    return std::nullopt;
  };
  const double outline_points = drawn_perimeter(input) / spacing;  // 0 / 0 only for a single point, refused later
  if (outline_points > limits.max_outline_points)
    return refuse("a detail of " + message_number(spacing) + " would put " + count_text(outline_points) +
                  " points on the outline, more than the limit of " + count_text(limits.max_outline_points));
  const double surface_points = estimate_lattice_points(signed_area(input), spacing);
  if (surface_points > limits.max_surface_points)
    return refuse("a detail of " + message_number(spacing) + " would put about " + count_text(surface_points) +
                  " points inside the outline, more than the limit of " + count_text(limits.max_surface_points));
  return spacing;
}

}  // namespace orchid

// The shared component rules, with the limits of format_limits.h.
#include "document/component_rules.h"

#include <cmath>
#include <cstdio>
#include <utility>
#include <vector>

#include "base/quote.h"
#include "document/color.h"
#include "document/format_limits.h"

namespace orchid {
namespace {

constexpr double kMaxCoordinateMetres = 1000.0;

bool whole(double x, double lo, double hi) { return std::floor(x) == x && x >= lo && x <= hi; }

}  // namespace

std::optional<ComponentKind> kind_from_name(std::string_view name) {
  const std::vector<std::pair<std::string_view, ComponentKind>> kinds = {{"sepal", ComponentKind::Sepal},
                                                                         {"petal", ComponentKind::Petal},
                                                                         {"labellum", ComponentKind::Labellum},
                                                                         {"column", ComponentKind::Column},
                                                                         {"cutout", ComponentKind::Cutout}};
  for (const auto& [n, k] : kinds)
    if (name == n) return k;
  return std::nullopt;
}

std::string unknown_kind_problem(std::string_view name) {
  return "unknown kind " + quoted_input(name, '"') +
         " (expected \"sepal\", \"petal\", \"labellum\", \"column\" or \"cutout\")";
}

std::string component_id_problem(const std::string& what, const std::string& id) {
  if (is_component_id(id)) return "";
  return what + " must be 1 to " + std::to_string(format::kMaxIdChars) + " letters, digits, '_' or '-', not " +
         quoted_input(id, '"');
}

std::string detail_problem(const std::string& what, double detail) {
  return detail > 0 ? "" : what + " must be a positive spacing in document units";
}

std::string layer_problem(const std::string& what, double layer) {
  if (whole(layer, 0, format::kMaxLayer)) return "";  // 1.0 is a whole number, as in JSON Schema
  return what + " must be a whole number from 0 (back) to " + std::to_string(format::kMaxLayer) + " (front)";
}

std::string color_problem(const std::string& what, const std::string& text) {
  if (color_from_hex(text)) return "";
  return what + " must be \"#rrggbb\" or \"#rgb\", not " + quoted_input(text, '"');
}

std::string ripple_height_problem(const std::string& what, double height) {
  return height >= 0 ? "" : what + " is not negative";
}

std::string ripple_count_problem(const std::string& what, double count) {
  if (whole(count, 0, format::kMaxRippleCount)) return "";
  return what + " is a whole number from 0 to " + std::to_string(format::kMaxRippleCount);
}

std::string depth_problem(const std::string& what, double depth) {
  if (depth >= format::kMinLabellumDepth && depth <= format::kMaxLabellumDepth) return "";
  return what + " is a number from 0 (a flat lip) to 1 (a pouch as deep as it is tall)";
}

std::string coordinate_problem(const std::string& what, double x, Units units) {
  if (!std::isfinite(x)) return what + " is out of range (not a finite number)";
  const double metres = metres_per_unit(units);
  if (std::fabs(x) * metres <= kMaxCoordinateMetres) return "";
  char buf[160];
  std::snprintf(buf, sizeof buf, " is %g, too far from the origin (at most %g %s)", x, kMaxCoordinateMetres / metres,
                units_name(units));
  return what + buf;
}

std::string three_strokes_kind_problem(const std::string& what, ComponentKind kind) {
  if (kind == ComponentKind::Sepal || kind == ComponentKind::Petal) return "";
  return what + " make sepals and petals, not a " + kind_name(kind);
}

std::string profile_kind_problem(const std::string& what, ComponentKind kind) {
  return kind == ComponentKind::Labellum ? "" : what + " makes a labellum only";
}

std::string three_stroke_missing_problem(const std::string& what) { return "a three-stroke part needs " + what + " too"; }

std::string three_stroke_points_problem(const std::string& what, std::size_t points) {
  if (points >= format::kMinThreeStrokePoints) return "";
  return what + " needs at least " + std::to_string(format::kMinThreeStrokePoints) + " points";
}

std::string profile_points_problem(const std::string& what, std::size_t points) {
  if (points >= format::kMinProfilePoints) return "";
  return what + " needs at least " + std::to_string(format::kMinProfilePoints) + " points";
}

std::string one_surface_problem(const std::string& outline, const std::string& profile) {
  return "a part is an " + outline + ", a " + profile + " or three strokes: one of them";
}

std::string duplicate_id_problem(const std::string& id, std::size_t first_line) {
  return "duplicate id " + quoted_input(id, '"') + " (first used at line " + std::to_string(first_line) + ")";
}

}  // namespace orchid

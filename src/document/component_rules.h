// The rules a component's fields keep, whichever format wrote them (the JSON reader's
// keys, the SVG reader's data-orchid-* attributes), so that both readers refuse the same
// values with the same words. Each *_problem returns what is wrong, naming the field as
// `what` (as the user wrote it: "\"detail\"", "data-orchid-detail"), or "" when nothing is.
#pragma once

#include <cstddef>
#include <optional>
#include <string>
#include <string_view>

#include "document/component.h"
#include "document/units.h"

namespace orchid {

// The kind named `name` ("sepal", "petal", "labellum", "column", "cutout"), or nullopt.
std::optional<ComponentKind> kind_from_name(std::string_view name);
// "unknown kind "NAME" (expected ...)".
std::string unknown_kind_problem(std::string_view name);

std::string component_id_problem(const std::string& what, const std::string& id);
std::string detail_problem(const std::string& what, double detail);
std::string layer_problem(const std::string& what, double layer);
std::string color_problem(const std::string& what, const std::string& text);
std::string ripple_height_problem(const std::string& what, double height);
std::string ripple_count_problem(const std::string& what, double count);
std::string depth_problem(const std::string& what, double depth);

// A canvas coordinate: finite and within a kilometre of the origin, which keeps every
// product in the geometry finite and every position representable in glTF's floats.
std::string coordinate_problem(const std::string& what, double x, Units units);

// Surfaces and kinds: three strokes (named together as `what`) make sepals and petals
// only, a profile a labellum only; each stroke has its fewest points.
std::string three_strokes_kind_problem(const std::string& what, ComponentKind kind);
std::string profile_kind_problem(const std::string& what, ComponentKind kind);
std::string three_stroke_missing_problem(const std::string& what);
std::string three_stroke_points_problem(const std::string& what, std::size_t points);
std::string profile_points_problem(const std::string& what, std::size_t points);
// A second surface where the part has one (an outline, a profile or three strokes).
std::string one_surface_problem(const std::string& outline, const std::string& profile);
// A component id used a second time; the first use is at `first_line`.
std::string duplicate_id_problem(const std::string& id, std::size_t first_line);

}  // namespace orchid

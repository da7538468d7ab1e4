// The canvas of an SVG drawing: SVG 1.1 sections 7.7 (viewBox) and 7.8
// (preserveAspectRatio), with the origin kept (see svg_units.h).
#include "document/svg_units.h"

#include <algorithm>
#include <cmath>
#include <string>
#include <vector>

#include "document/component_rules.h"
#include "document/svg_length.h"

namespace orchid {
namespace {

// The root's width or height, when it has one with a size.
std::optional<SvgLength> read_size(const SvgElement& root, const char* name, const SvgReport& report, bool& ok,
                                   std::optional<SvgUnit>& unit) {
  const XmlAttribute* a = root.attribute(name);
  if (!a) return std::nullopt;
  SvgSyntaxError e;
  auto length = parse_svg_length(a->value, e);
  if (!length) {
    report.syntax(*a, e, ""), ok = false;
    return std::nullopt;
  }
  if (length->unit == SvgUnit::Percent) return std::nullopt;  // a share of a window: no size of its own
  auto mm = svg_unit_mm(length->unit);
  if (!mm) {
    report.at(a->value_offset, "", std::string("the drawing's ") + name + " in em or ex has no size without a font");
    ok = false;
    return std::nullopt;
  }
  if (!(length->value > 0)) {
    report.at(a->value_offset, "", std::string("the drawing's ") + name + " must be positive");
    ok = false;
    return std::nullopt;
  }
  if (!unit) unit = length->unit;
  return length;
}

Units units_of(std::optional<SvgUnit> unit) {
  if (!unit) return Units::Pixels;
  switch (*unit) {
    case SvgUnit::Mm: case SvgUnit::In: case SvgUnit::Pt: case SvgUnit::Pc: return Units::Millimetres;
    case SvgUnit::Cm: return Units::Centimetres;
    default: return Units::Pixels;
  }
}

// The document units a length unit is, if any.
std::optional<Units> own_units(SvgUnit unit) {
  switch (unit) {
    case SvgUnit::None: case SvgUnit::Px: return Units::Pixels;
    case SvgUnit::Mm: return Units::Millimetres;
    case SvgUnit::Cm: return Units::Centimetres;
    default: return std::nullopt;
  }
}

// A length (of a unit with a size) in document units: exact when its unit is theirs (a
// px page in a px document is its number, not that number in mm and back), through
// millimetres otherwise.
double in_units(SvgUnit unit, double value, Units units) {
  if (own_units(unit) == units) return value;
  return value * *svg_unit_mm(unit) * units_per_mm(units);
}

Units read_units(const SvgElement& root, std::optional<SvgUnit> unit, const SvgReport& report, bool& ok) {
  const XmlAttribute* a = root.attribute("data-orchid-units");
  if (!a) return units_of(unit);
  for (Units u : {Units::Millimetres, Units::Centimetres, Units::Metres, Units::Pixels})
    if (a->value == units_name(u)) return u;
  report.at(a->value_offset, "", "unknown units " + quoted_input(a->value, '"') +
                                     " in data-orchid-units (expected \"mm\", \"cm\", \"m\" or \"px\")");
  ok = false;
  return Units::Millimetres;
}

// The viewBox's four numbers, or nullopt (with a problem when it is there but wrong).
std::optional<std::vector<double>> read_view_box(const SvgElement& root, const SvgReport& report, bool& ok) {
  const XmlAttribute* a = root.attribute("viewBox");
  if (!a) return std::nullopt;
  SvgSyntaxError e;
  auto numbers = parse_svg_numbers(a->value, e, 5);
  if (!numbers) {
    report.syntax(*a, e, ""), ok = false;
  } else if (numbers->size() != 4) {
    report.at(a->value_offset, "", "a viewBox is four numbers, min-x min-y width height, not " +
                                       std::to_string(numbers->size()));
    ok = false;
  } else if (!((*numbers)[2] > 0) || !((*numbers)[3] > 0)) {
    report.at(a->value_offset, "", "a viewBox's width and height must be positive, not " +
                                       message_number((*numbers)[2]) + " by " + message_number((*numbers)[3]));
    ok = false;
  } else {
    return numbers;
  }
  return std::nullopt;
}

// preserveAspectRatio: whether the scale is uniform, and if so whether it is the larger
// (slice) of the two. SVG 1.1 section 7.8: ["defer"] <align> [meet|slice].
bool read_aspect(const SvgElement& root, const SvgReport& report, bool& uniform, bool& slice) {
  uniform = true, slice = false;
  const XmlAttribute* a = root.attribute("preserveAspectRatio");
  if (!a) return true;
  std::vector<std::string> words;
  std::string w;
  for (char c : a->value + " ") {
    if (c == ' ' || c == '\t' || c == '\n' || c == '\r') {
      if (!w.empty()) words.push_back(w), w.clear();
    } else {
      w += c;
    }
  }
  std::size_t i = !words.empty() && words[0] == "defer" ? 1 : 0;
  static const std::vector<std::string> aligns = {"none",     "xMinYMin", "xMidYMin", "xMaxYMin", "xMinYMid",
                                                  "xMidYMid", "xMaxYMid", "xMinYMax", "xMidYMax", "xMaxYMax"};
  bool good = i < words.size() && std::find(aligns.begin(), aligns.end(), words[i]) != aligns.end();
  if (good) uniform = words[i++] != "none";
  if (good && i < words.size()) {
    good = words[i] == "meet" || words[i] == "slice";
    slice = words[i++] == "slice";
  }
  if (good && i == words.size()) return true;
  report.at(a->value_offset, "", "preserveAspectRatio must be [defer] none|xMinYMin|...|xMaxYMax [meet|slice], not " +
                                     quoted_input(a->value));
  return false;
}

std::optional<Vec2> read_head(const SvgElement& root, const SvgCanvas& canvas, const SvgReport& report) {
  const XmlAttribute* a = root.attribute("data-orchid-head");
  if (!a) return std::nullopt;
  SvgSyntaxError e;
  auto numbers = parse_svg_numbers(a->value, e, 3);
  if (!numbers) {
    report.syntax(*a, e, "");
  } else if (numbers->size() != 2) {
    report.at(a->value_offset, "", "data-orchid-head is a canvas point \"X Y\" (two numbers), not " +
                                       std::to_string(numbers->size()) + " numbers");
  } else {
    for (double x : *numbers)
      if (auto problem = coordinate_problem("data-orchid-head", x, canvas.units); !problem.empty()) {
        report.at(a->value_offset, "", problem);
        return Vec2{0, 0};
      }
    return Vec2{(*numbers)[0], (*numbers)[1]};
  }
  return Vec2{0, 0};
}

}  // namespace

double units_per_mm(Units units) { return 0.001 / metres_per_unit(units); }

std::optional<SvgCanvas> read_svg_canvas(const SvgElement& root, const SvgReport& report) {
  bool ok = true;
  std::optional<SvgUnit> unit;  // of the first of width and height with a size
  const auto width_length = read_size(root, "width", report, ok, unit);
  const auto height_length = read_size(root, "height", report, ok, unit);
  SvgCanvas canvas;
  canvas.units = read_units(root, unit, report, ok);
  const double per_mm = units_per_mm(canvas.units);
  canvas.tolerance = kSvgFlatteningMm * per_mm;
  const double px = in_units(SvgUnit::Px, 1, canvas.units);  // document units per px
  // The page's width and height in document units.
  std::optional<double> width, height;
  if (width_length) width = in_units(width_length->unit, width_length->value, canvas.units);
  if (height_length) height = in_units(height_length->unit, height_length->value, canvas.units);
  auto view_box = read_view_box(root, report, ok);
  bool uniform = true, slice = false;
  ok = read_aspect(root, report, uniform, slice) && ok;
  if (!ok) return std::nullopt;
  double sx = px, sy = px;
  if (view_box) {
    const double vw = (*view_box)[2], vh = (*view_box)[3];
    if (width) sx = *width / vw;
    if (height) sy = *height / vh;
    if (width && !height) sy = sx;  // the height follows the viewBox's aspect
    if (height && !width) sx = sy;
    if (uniform) sx = sy = slice ? std::max(sx, sy) : std::min(sx, sy);
  }
  if (!(std::isfinite(sx) && std::isfinite(sy) && sx > 0 && sy > 0)) {
    report.at(root.offset, "", "the drawing's width, height and viewBox give a scale of " + message_number(sx) +
                                   " by " + message_number(sy) + " document units per user unit, which is not usable");
    return std::nullopt;
  }
  canvas.to_canvas = Affine{sx, 0, 0, -sy, 0, 0};
  if (view_box)
    canvas.head = canvas.to_canvas.apply({(*view_box)[0] + (*view_box)[2] / 2, (*view_box)[1] + (*view_box)[3] / 2});
  else if (width && height)
    canvas.head = {*width / 2, -*height / 2};
  const std::size_t before = report.problems.size();
  if (auto head = read_head(root, canvas, report)) canvas.head = *head;
  if (report.problems.size() != before) return std::nullopt;
  return canvas;
}

}  // namespace orchid

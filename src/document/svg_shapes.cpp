// Shapes to strokes: paths flattened by flatten_svg_path; rect, circle and ellipse
// written as the path data SVG 1.1 section 9 defines them by (arcs for the corners and
// curves) and flattened the same way; line, polyline and polygon as their points.
#include "document/svg_shapes.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <optional>

#include "document/component_rules.h"
#include "document/svg_length.h"
#include "document/svg_path.h"

namespace orchid {
namespace {

constexpr double kPxPerMm = 96 / 25.4;

struct ShapeReader {
  const SvgElement& e;
  const SvgReport& report;
  const std::string& component;
  bool ok = true;

  // A coordinate or length attribute in user units (a unit converts at 96 px to the
  // inch, as SVG says); `fallback` when absent, nullopt (a problem placed) when wrong.
  std::optional<double> parsed(const char* name, double fallback) {
    const XmlAttribute* a = e.attribute(name);
    if (!a) return fallback;
    SvgSyntaxError err;
    auto l = parse_svg_length(a->value, err);
    if (!l) {
      report.syntax(*a, err, component), ok = false;
      return std::nullopt;
    }
    if (l->unit == SvgUnit::None || l->unit == SvgUnit::Px) return l->value;
    auto mm = svg_unit_mm(l->unit);
    if (!mm) {
      report.at(a->value_offset, component, std::string("in '") + name + "': percentages, em and ex have no size here");
      ok = false;
      return std::nullopt;
    }
    return l->value * *mm * kPxPerMm;
  }
  double length(const char* name, double fallback) { return parsed(name, fallback).value_or(fallback); }
  // A radius or size: negative is an error (SVG 1.1 section 9), zero renders nothing.
  double size(const char* name, double fallback) {
    const std::optional<double> x = parsed(name, fallback);
    if (x && *x < 0 && e.attribute(name)) {
      report.at(e.attribute(name)->value_offset, component, std::string("in '") + name + "': a negative size");
      ok = false;
    }
    return x.value_or(fallback);
  }
  // `a` + `b` (a coordinate and a size the shape reaches to), which must be a finite
  // number: a message of the shape's own attributes, not of the path data it stands for.
  bool reaches(double a, double b, const char* what) {
    if (std::isfinite(a + b) && std::isfinite(a - b)) return true;
    report.at(e.offset, component, std::string(what) + " is past the largest number (" + number_text(a) + " and " +
                                       number_text(b) + ")");
    return ok = false;
  }
  static std::string number_text(double x) {
    char buf[40];
    std::snprintf(buf, sizeof buf, "%g", x);
    return buf;
  }
};

std::string number(double x) {
  char buf[40];
  std::snprintf(buf, sizeof buf, "%.17g ", x);
  return buf;
}

// The path data of a rect with corners rx, ry (SVG 1.1 section 9.2), an ellipse
// (section 9.4) or a circle.
std::string rect_path(double x, double y, double w, double h, double rx, double ry) {
  auto n = [](double v) { return number(v); };
  if (rx <= 0 || ry <= 0)
    return "M" + n(x) + n(y) + "H" + n(x + w) + "V" + n(y + h) + "H" + n(x) + "Z";
  const std::string arc = "A" + n(rx) + n(ry) + "0 0 1 ";
  return "M" + n(x + rx) + n(y) + "H" + n(x + w - rx) + arc + n(x + w) + n(y + ry) + "V" + n(y + h - ry) + arc +
         n(x + w - rx) + n(y + h) + "H" + n(x + rx) + arc + n(x) + n(y + h - ry) + "V" + n(y + ry) + arc + n(x + rx) +
         n(y) + "Z";
}

std::string ellipse_path(double cx, double cy, double rx, double ry) {
  const std::string arc = "A" + number(rx) + number(ry) + "0 0 1 ";
  return "M" + number(cx + rx) + number(cy) + arc + number(cx - rx) + number(cy) + arc + number(cx + rx) +
         number(cy) + "Z";
}

// The path data a rect, circle or ellipse stands for; "" when it renders nothing.
std::string shape_path(std::string_view name, ShapeReader& r) {
  if (name == "rect") {
    const double x = r.length("x", 0), y = r.length("y", 0), w = r.size("width", 0), h = r.size("height", 0);
    double rx = r.size("rx", -1), ry = r.size("ry", -1);
    if (!r.e.attribute("rx")) rx = -1;
    if (!r.e.attribute("ry")) ry = -1;
    if (rx < 0) rx = std::max(ry, 0.0);  // one radius given stands for both
    if (ry < 0) ry = rx;
    if (w <= 0 || h <= 0 || !r.ok) return "";
    if (!r.reaches(x, w, "x + width") || !r.reaches(y, h, "y + height")) return "";
    return rect_path(x, y, w, h, std::min(rx, w / 2), std::min(ry, h / 2));
  }
  const double cx = r.length("cx", 0), cy = r.length("cy", 0);
  const double rx = r.size(name == "circle" ? "r" : "rx", 0), ry = name == "circle" ? rx : r.size("ry", 0);
  if (rx <= 0 || ry <= 0 || !r.ok) return "";
  const bool circle = name == "circle";
  if (!r.reaches(cx, rx, circle ? "cx + r" : "cx + rx") || !r.reaches(cy, ry, circle ? "cy + r" : "cy + ry")) return "";
  return ellipse_path(cx, cy, rx, ry);
}

// Flattens path data; `placed` is the attribute a problem is placed in, or nullptr for
// data written from a shape's attributes (a problem then stands at the element).
bool flatten(std::string_view d, const XmlAttribute* placed, const ShapeReader& r, const Affine& ctm,
             SvgShapeBudget& budget, std::vector<SvgStroke>& out) {
  SvgFlattenOptions options;
  options.tolerance = budget.tolerance;
  options.max_points = std::min(budget.per_stroke, budget.remaining);
  std::vector<SvgSubpath> subpaths;
  SvgSyntaxError err;
  if (!flatten_svg_path(d, ctm, options, subpaths, err)) {
    if (options.max_points < budget.per_stroke)
      err.message += " (the drawing's budget of points is spent: at most " + std::to_string(budget.remaining) +
                     " were left)";
    if (placed)
      r.report.syntax(*placed, err, r.component);
    else
      r.report.at(r.e.offset, r.component, err.message);
    return false;
  }
  for (SvgSubpath& s : subpaths) {  // offsets in the attribute become offsets in the file
    budget.remaining -= std::min(budget.remaining, s.points.size());
    for (std::size_t& o : s.offsets) o = placed ? placed->file_offset(o) : r.e.offset;
    out.push_back(std::move(s));
  }
  return true;
}

// line, polyline, polygon: their points, mapped.
bool point_shape(std::string_view name, ShapeReader& r, const Affine& ctm, SvgShapeBudget& budget,
                 std::vector<SvgStroke>& out) {
  std::vector<double> xy;
  std::size_t at = r.e.offset;
  if (name == "line") {
    xy = {r.length("x1", 0), r.length("y1", 0), r.length("x2", 0), r.length("y2", 0)};
  } else if (const XmlAttribute* points = r.e.attribute("points")) {
    at = points->value_offset;
    SvgSyntaxError err;
    auto numbers = parse_svg_numbers(points->value, err, 2 * std::min(budget.per_stroke, budget.remaining) + 1);
    if (!numbers) {
      r.report.syntax(*points, err, r.component);
      return false;
    }
    if (numbers->size() % 2) {
      r.report.at(at, r.component, "in 'points': an odd count of numbers (" + std::to_string(numbers->size()) +
                                       "): each point is x and y");
      return false;
    }
    xy = std::move(*numbers);
  }
  if (!r.ok) return false;
  if (xy.size() < 4) return true;  // fewer than two points render nothing
  SvgStroke s;
  s.closed = name == "polygon";
  for (std::size_t i = 0; i + 1 < xy.size(); i += 2) {
    s.points.push_back(ctm.apply({xy[i], xy[i + 1]}));
    s.offsets.push_back(at);
  }
  budget.remaining -= std::min(budget.remaining, s.points.size());
  out.push_back(std::move(s));
  return true;
}

// Ends where it began: closed, the repeated point dropped. Every point finite and on
// the canvas, or a problem at the first that is not.
bool finish(SvgStroke& s, const ShapeReader& r, Units units) {
  if (s.points.size() > 1 && s.points.back() == s.points.front()) {
    s.points.pop_back(), s.offsets.pop_back();
    s.closed = true;
  }
  for (std::size_t i = 0; i < s.points.size(); ++i)
    for (double x : {s.points[i].x, s.points[i].y})
      if (auto problem = coordinate_problem("a point of the stroke", x, units); !problem.empty()) {
        r.report.at(s.offsets[i], r.component, problem + " on the canvas");
        return false;
      }
  return true;
}

}  // namespace

bool is_svg_shape(std::string_view name) {
  return name == "path" || name == "rect" || name == "circle" || name == "ellipse" || name == "line" ||
         name == "polyline" || name == "polygon";
}

bool svg_shape_strokes(const SvgElement& e, std::string_view name, const Affine& ctm, SvgShapeBudget& budget,
                       const SvgReport& report, const std::string& component, std::vector<SvgStroke>& out) {
  ShapeReader r{e, report, component};
  if (budget.remaining == 0) {
    report.at(e.offset, component, "the drawing's strokes flatten to more points than its budget allows");
    return false;
  }
  const std::size_t first = out.size();
  bool ok = true;
  if (name == "path") {
    if (const XmlAttribute* d = e.attribute("d")) ok = flatten(d->value, d, r, ctm, budget, out);
  } else if (name == "rect" || name == "circle" || name == "ellipse") {
    const std::string d = shape_path(name, r);
    ok = r.ok && (d.empty() || flatten(d, nullptr, r, ctm, budget, out));
  } else {
    ok = point_shape(name, r, ctm, budget, out);
  }
  for (std::size_t i = first; ok && i < out.size(); ++i) ok = finish(out[i], r, budget.units);
  return ok;
}

}  // namespace orchid

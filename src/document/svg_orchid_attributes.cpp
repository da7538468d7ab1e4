// The data-orchid-* attributes, each value read as SVG numbers and checked by the
// shared component rules.
#include "document/svg_orchid_attributes.h"

#include <algorithm>
#include <cmath>
#include <string_view>
#include <vector>

#include "document/component_rules.h"
#include "document/field_reader.h"
#include "document/svg_length.h"

namespace orchid {
namespace {

constexpr std::string_view kPrefix = "data-orchid-";

const std::vector<std::string>& component_names() {
  static const std::vector<std::string> names = {"kind", "layer", "detail", "color", "snap", "ripple-height",
                                                 "ripple-count", "depth", "modifiers"};
  return names;
}

std::vector<std::string> allowed(SvgPlace place) {
  switch (place) {
    case SvgPlace::Root: return {"units", "head", "name"};
    case SvgPlace::Layer: return {"layer"};
    case SvgPlace::Group: return {};
    case SvgPlace::Component: return component_names();
    case SvgPlace::Stroke: return {"stroke"};
    case SvgPlace::LoneShape: {
      auto names = component_names();
      names.push_back("stroke");
      return names;
    }
  }
  return {};
}

const char* where(const std::string& name) {
  if (name == "units" || name == "head" || name == "name") return "the root <svg>";
  if (name == "stroke") return "a stroke (a path or shape) of a component";
  return "a component (a group with data-orchid-kind, or a group in a layer labelled by a kind)";
}

// One number, or nullopt with a problem at the attribute.
std::optional<double> number(const XmlAttribute& a, const SvgReport& report, const std::string& component) {
  SvgSyntaxError e;
  auto numbers = parse_svg_numbers(a.value, e, 2);
  if (!numbers) {
    report.syntax(a, e, component);
  } else if (numbers->size() != 1) {
    report.at(a.value_offset, component, quoted_input(a.name) + " must be one number");
  } else {
    return (*numbers)[0];
  }
  return std::nullopt;
}

// One number checked by `rule`, into `out`. Whether it was absent or good.
template <typename Rule, typename T>
bool checked(const SvgElement& e, const char* name, Rule rule, const SvgReport& report, const std::string& component,
             T& out) {
  const XmlAttribute* a = e.attribute(std::string(kPrefix) + name);
  if (!a) return true;
  auto x = number(*a, report, component);
  if (!x) return false;
  if (auto problem = rule(a->name, *x); !problem.empty()) {
    report.at(a->value_offset, component, problem);
    return false;
  }
  out = static_cast<T>(*x);
  return true;
}

}  // namespace

bool check_orchid_attributes(const SvgElement& e, SvgPlace place, const SvgReport& report,
                             const std::string& component) {
  static const std::vector<std::string> known = {"units", "head", "name", "kind", "stroke", "layer", "detail",
                                                 "color", "snap", "ripple-height", "ripple-count", "depth",
                                                 "modifiers"};
  const std::vector<std::string> here = allowed(place);
  bool ok = true;
  for (const XmlAttribute& a : e.attributes) {
    if (a.name.compare(0, kPrefix.size(), kPrefix) != 0) continue;
    const std::string name = a.name.substr(kPrefix.size());
    const std::size_t at = a.name_offset;
    if (std::find(here.begin(), here.end(), name) != here.end()) continue;
    ok = false;
    if (std::find(known.begin(), known.end(), name) == known.end()) {
      const auto best = closest_key(name, known);
      report.at(at, component, "unknown attribute " + quoted_input(a.name) +
                                   (best ? " (did you mean 'data-orchid-" + *best + "'?)" : ""));
    } else {
      report.at(at, component, quoted_input(a.name) + " goes on " + where(name) + ", not here");
    }
  }
  return ok;
}

std::optional<ComponentKind> read_orchid_kind(const XmlAttribute& a, const SvgReport& report) {
  auto kind = kind_from_name(a.value);
  if (!kind) report.at(a.value_offset, "", unknown_kind_problem(a.value) + " in data-orchid-kind");
  return kind;
}

std::optional<SvgStrokeRole> read_orchid_role(const XmlAttribute& a, const SvgReport& report,
                                              const std::string& component) {
  const std::vector<std::pair<std::string, SvgStrokeRole>> roles = {{"axis", SvgStrokeRole::Axis},
                                                                    {"left", SvgStrokeRole::Left},
                                                                    {"right", SvgStrokeRole::Right},
                                                                    {"outline", SvgStrokeRole::Outline},
                                                                    {"profile", SvgStrokeRole::Profile}};
  for (const auto& [name, role] : roles)
    if (a.value == name) return role;
  report.at(a.value_offset, component, "unknown stroke role " + quoted_input(a.value, '"') +
                                           " in data-orchid-stroke (expected \"axis\", \"left\", \"right\", "
                                           "\"outline\" or \"profile\")");
  return std::nullopt;
}

std::optional<int> read_orchid_layer(const XmlAttribute& a, const SvgReport& report, const std::string& component) {
  auto x = number(a, report, component);
  if (!x) return std::nullopt;
  if (auto problem = layer_problem(a.name, *x); !problem.empty()) {
    report.at(a.value_offset, component, problem);
    return std::nullopt;
  }
  return static_cast<int>(*x);
}

bool read_orchid_fields(const SvgElement& e, const SvgReport& report, Component& c) {
  bool ok = true;
  double detail = 0;
  const bool has_detail = e.attribute("data-orchid-detail") != nullptr;
  ok = checked(e, "detail", detail_problem, report, c.id, detail) && ok;
  if (has_detail && ok) c.detail = detail, c.detail_offset = e.attribute("data-orchid-detail")->value_offset;
  if (const XmlAttribute* layer = e.attribute("data-orchid-layer")) {
    if (auto l = read_orchid_layer(*layer, report, c.id)) c.layer = *l; else ok = false;
  }
  if (const XmlAttribute* snap = e.attribute("data-orchid-snap")) {
    if (snap->value == "true" || snap->value == "false") {
      c.snap = snap->value == "true";
    } else {
      report.at(snap->value_offset, c.id, "data-orchid-snap must be \"true\" or \"false\", not " +
                                              quoted_input(snap->value, '"'));
      ok = false;
    }
  }
  if (const XmlAttribute* color = e.attribute("data-orchid-color")) {
    if (auto problem = color_problem(color->name, color->value); problem.empty()) {
      c.material.color = *color_from_hex(color->value), c.material.color_given = true;
    } else {
      report.at(color->value_offset, c.id, problem);
      ok = false;
    }
  }
  ok = checked(e, "ripple-height", ripple_height_problem, report, c.id, c.ripple_height) && ok;
  ok = checked(e, "ripple-count", ripple_count_problem, report, c.id, c.ripple_count) && ok;
  ok = checked(e, "depth", depth_problem, report, c.id, c.depth) && ok;
  return ok;
}

}  // namespace orchid

// The data-orchid-* attributes (DESIGN.md section 3): which element may carry which,
// and their values, checked by the rules JSON components keep (component_rules.h). An
// unknown data-orchid-* attribute is an error at its name, as an unknown JSON key is.
#pragma once

#include <optional>
#include <string>

#include "document/component.h"
#include "document/svg_part.h"
#include "document/svg_report.h"
#include "document/svg_tree.h"

namespace orchid {

// What an element is to the reader, for which data-orchid-* attributes it may carry.
enum class SvgPlace {
  Root,       // data-orchid-units, -head, -name
  Layer,      // an Inkscape layer: data-orchid-layer
  Group,      // a group that is no component: none
  Component,  // a group (or layer) that is a component: kind, layer, detail, color, snap, ripple-*, depth,
              // modifiers
  Stroke,     // a shape in a component: data-orchid-stroke
  LoneShape,  // a shape that is a component of its own: a component's and a stroke's
};

// A problem for each data-orchid-* attribute of `e` that is unknown (suggesting the
// nearest known name) or out of its place. Whether there was none.
bool check_orchid_attributes(const SvgElement& e, SvgPlace place, const SvgReport& report,
                             const std::string& component);

// data-orchid-kind's kind; nullopt (with a problem) for an unknown one.
std::optional<ComponentKind> read_orchid_kind(const XmlAttribute& a, const SvgReport& report);
// data-orchid-stroke's role; nullopt (with a problem) for an unknown one.
std::optional<SvgStrokeRole> read_orchid_role(const XmlAttribute& a, const SvgReport& report,
                                              const std::string& component);
// data-orchid-layer's layer; nullopt (with a problem) when it is not one.
std::optional<int> read_orchid_layer(const XmlAttribute& a, const SvgReport& report, const std::string& component);

// A component's detail, layer, snap, colour, ripple and depth from `e` into `c` (its
// kind and layer already set). Whether all read well.
bool read_orchid_fields(const SvgElement& e, const SvgReport& report, Component& c);

}  // namespace orchid

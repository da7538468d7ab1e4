// The walk over an SVG drawing (DESIGN.md section 3): which elements are components and
// which strokes each holds. A group with data-orchid-kind is a component; so is a group
// directly in an Inkscape layer labelled "sepals", "petals", "labellum" or "column"
// (taking that kind), and a shape outside any component (of the kind data-orchid-kind
// or its layer names, else a cutout). Transforms compose from the root down; display:none
// hides a subtree, visibility:hidden a shape; defs, metadata, namedview, text, images and
// elements of other namespaces draw nothing; <use> is refused. The walk keeps its own
// stack, so no nesting overflows the machine's.
#pragma once

#include <cstddef>
#include <vector>

#include "document/read_limits.h"
#include "document/svg_part.h"
#include "document/svg_report.h"
#include "document/svg_tree.h"
#include "document/svg_units.h"

namespace orchid {

struct SvgWalk {
  std::vector<SvgPart> parts;          // in document order
  std::vector<std::size_t> metadata;   // the <metadata> elements, for operations
};

// Walks `tree`; false with problems at their places (a bad transform, a bad path, a
// component inside a component, ...), the walk going on to find more.
bool walk_svg(const SvgTree& tree, const SvgCanvas& canvas, const ReadLimits& limits, const SvgReport& report,
              SvgWalk& out);

// The label of an Inkscape layer that gives its components a kind: sepals, petals,
// labellum or column (either case, singular or plural); nullopt for any other.
std::optional<ComponentKind> layer_label_kind(std::string_view label);

}  // namespace orchid

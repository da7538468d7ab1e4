// A component from the strokes the SVG walk gathered (DESIGN.md section 3): each stroke's
// role from data-orchid-stroke, a lone closed stroke with none being the outline; open
// outline strokes joined into one (join_outline.h); the surface's strokes checked by the
// rules JSON components keep (component_rules.h), each problem at the stroke's element
// and naming it by its id.
#pragma once

#include <optional>
#include <string>

#include "document/component.h"
#include "document/read_limits.h"
#include "document/svg_part.h"
#include "document/svg_report.h"
#include "document/svg_tree.h"

namespace orchid {

// The component `part` makes, with the id `id`, an outline joined from several strokes
// holding at most limits.max_stroke_points, its modifiers read within `limits`; nullopt
// with problems placed.
std::optional<Component> svg_component(const SvgPart& part, const SvgTree& tree, const std::string& id,
                                       ReadLimits limits, const SvgReport& report);

}  // namespace orchid

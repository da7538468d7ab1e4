// Reading an SVG drawing, as Inkscape saves one, into the same Document the JSON reader
// makes (DESIGN.md section 3, issue 12): its units and canvas (svg_units.h), its groups,
// layers and strokes (svg_walk.h) made components (svg_component.h), and operations from
// its <metadata> (svg_metadata_ops.h). Every problem is placed at FILE:LINE:COL.
#pragma once

#include <optional>
#include <string_view>

#include "base/problems.h"
#include "document/document.h"
#include "document/read_limits.h"

namespace orchid {

// Whether `text` is XML to the readers: its first byte but white space and a UTF-8
// BOM is '<' (a JSON document starts with '{').
bool looks_like_xml(std::string_view text);

// Parses and checks the drawing; collects every problem it can find and returns nullopt
// if there was any. The file's size is the caller's to check (read_document does).
std::optional<Document> read_svg(const SourceFile& source, Problems& problems, ReadLimits limits = {});

}  // namespace orchid

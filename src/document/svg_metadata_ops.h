// Operations kept in an SVG drawing (DESIGN.md section 3): an "orchid-ops/1" JSON
// document as the text of a <metadata> element, or of a child element of one (Inkscape
// keeps unknown metadata children, e.g. <orchid:ops xmlns:orchid="...">), plain or in a
// CDATA section. It is read by the JSON operations reader from a decoded copy of the
// JSON's bytes (json_in_svg.h), so that each problem and each operation is placed at its
// line and column of the SVG file.
#pragma once

#include <cstddef>
#include <memory>
#include <optional>
#include <vector>

#include "document/operation.h"
#include "document/read_limits.h"
#include "document/svg_tree.h"

namespace orchid {

// The operations of the first text starting with '{' in the `metadata` elements of
// `tree`: none when there is none; nullopt with problems when it does not read.
std::optional<std::vector<Operation>> svg_metadata_ops(const SvgTree& tree, const std::vector<std::size_t>& metadata,
                                                       const std::shared_ptr<const SourceFile>& source,
                                                       Problems& problems, ReadLimits limits);

}  // namespace orchid

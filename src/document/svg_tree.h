// An SVG file as a tree of elements that remember where they stand in the file: parsed
// by pugixml (which expands no entity and reads no external file: a DOCTYPE's
// declarations are skipped, a reference to one is kept as written), then copied into
// plain values so that pugixml's types stay in svg_tree.cpp.
#pragma once

#include <cstddef>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "base/budget.h"
#include "base/problems.h"
#include "document/xml_attributes.h"

namespace orchid {

// Character data of an element: a text node or a CDATA section.
struct SvgText {
  std::string text;         // as pugixml decoded it
  std::size_t offset = 0;   // in the file, of its first byte
  std::size_t end = 0;      // in the file, just past its last byte (references still written)
};

struct SvgElement {
  static constexpr std::size_t kNone = static_cast<std::size_t>(-1);
  std::string name;          // qualified, as written: "g", "sodipodi:namedview"
  std::size_t offset = 0;    // in the file, of the name (just after '<')
  std::size_t parent = kNone;
  std::size_t depth = 0;     // the root is 0
  std::vector<std::size_t> children;  // element children, in order
  std::vector<XmlAttribute> attributes;
  std::vector<SvgText> texts;

  // The attribute of that qualified name, or nullptr.
  const XmlAttribute* attribute(std::string_view qualified) const;
};

struct SvgTreeLimits {
  std::size_t max_elements = budget::kSvgElements;
  std::size_t max_depth = budget::kSvgDepth;
};

// elements[0] is the root; every other element comes after its parent (document order).
struct SvgTree {
  std::vector<SvgElement> elements;
};

// Parses the whole of `source`. Malformed XML is a problem at pugixml's offset with its
// description; so is a root that is not <svg>, or a tree past `limits`.
std::optional<SvgTree> parse_svg_tree(const SourceFile& source, Problems& problems, SvgTreeLimits limits = {});

}  // namespace orchid

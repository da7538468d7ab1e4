// The attributes of an XML start tag, read from the file's own text with the byte
// offset of each value, since pugixml keeps offsets of nodes but not of attributes:
// every problem in an attribute (a bad path command, a wrong number) is then placed at
// its line and column.
#pragma once

#include <cstddef>
#include <string>
#include <string_view>
#include <vector>

namespace orchid {

struct XmlAttribute {
  std::string name;   // qualified, as written: "d", "inkscape:label"
  std::size_t name_offset = 0;  // in the file
  std::string value;  // with character references and the five predefined entities decoded
  std::size_t value_offset = 0;  // in the file, of the value's first byte (just after its quote)
  // When `value` is not the file's bytes (it had references): the file offset of each
  // byte of `value`. Empty when value[i] stands at value_offset + i.
  std::vector<std::size_t> raw_offsets;

  // The file offset of byte `i` of `value` (i == value.size(): the closing quote).
  std::size_t file_offset(std::size_t i) const;
};

// The text the reference `ref` (what stands between '&' and ';') stands for: one of the
// five predefined entities or a character reference; "" for any other (a custom entity,
// which is never expanded).
std::string xml_reference_text(std::string_view ref);

// The ';' ending the reference that starts with the '&' at `amp` of `text`, looked for
// no further than a reference's longest (&#x10FFFF;) nor past `end`; npos if none.
std::size_t reference_end(std::string_view text, std::size_t amp, std::size_t end);

// The attributes of the start tag whose element name begins at `name_offset` of `text`
// (pugixml's offset_debug() of an element), in the order written. The tag is taken to
// be well formed (pugixml has parsed it); the scan stops at its end or at the end of
// `text` whatever it meets, and never reads past either.
std::vector<XmlAttribute> scan_start_tag(std::string_view text, std::size_t name_offset);

// The first attribute of `attributes` whose name an earlier one has already (XML 1.0
// section 3.1, "Unique Att Spec": such a tag is not well formed, and pugixml does not
// check it); nullptr if none. Linear in the number of attributes.
const XmlAttribute* repeated_attribute(const std::vector<XmlAttribute>& attributes);

}  // namespace orchid

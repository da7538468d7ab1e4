// The SVG tree: pugixml's parse (iterative, so deep nesting cannot overflow the stack),
// copied into SvgElements by an explicit stack, each with its start tag's attributes
// read from the file text (xml_attributes.h).
#include "document/svg_tree.h"

#include <pugixml.hpp>

#include <algorithm>
#include <utility>

#include "base/quote.h"

namespace orchid {
namespace {

std::string local_name(const std::string& qualified) {
  const std::size_t colon = qualified.find(':');
  return colon == std::string::npos ? qualified : qualified.substr(colon + 1);
}

void copy_texts(const pugi::xml_node& node, std::string_view file, SvgElement& e) {
  for (pugi::xml_node c = node.first_child(); c; c = c.next_sibling()) {
    if (c.type() != pugi::node_pcdata && c.type() != pugi::node_cdata) continue;
    SvgText t;
    t.text = c.value();
    t.offset = static_cast<std::size_t>(c.offset_debug());
    // A text runs to the next markup; CDATA to its "]]>".
    t.end = std::min(file.size(), file.find(c.type() == pugi::node_cdata ? "]]>" : "<", t.offset));
    e.texts.push_back(std::move(t));
  }
}

// Copies pugixml's tree below `root` into `tree`, breadth of each element in order.
// false with a problem past the limits.
bool copy_tree(const pugi::xml_node& root, const SourceFile& source, Problems& problems, SvgTreeLimits limits,
               SvgTree& tree) {
  std::vector<std::pair<pugi::xml_node, std::size_t>> stack = {{root, SvgElement::kNone}};
  while (!stack.empty()) {
    auto [node, parent] = stack.back();
    stack.pop_back();
    const std::size_t offset = static_cast<std::size_t>(node.offset_debug());
    if (tree.elements.size() >= limits.max_elements) {
      problems.at(source, offset, "",
                  "the drawing has more than " + std::to_string(limits.max_elements) + " elements, the limit");
      return false;
    }
    SvgElement e;
    e.name = node.name();
    e.offset = offset;
    e.parent = parent;
    e.depth = parent == SvgElement::kNone ? 0 : tree.elements[parent].depth + 1;
    if (e.depth > limits.max_depth) {
      problems.at(source, offset, "",
                  "the drawing nests elements more than " + std::to_string(limits.max_depth) + " deep, the limit");
      return false;
    }
    e.attributes = scan_start_tag(source.text(), offset);
    if (const XmlAttribute* again = repeated_attribute(e.attributes)) {
      problems.at(source, again->name_offset, "",
                  "malformed XML: the attribute " + quoted_input(again->name) + " is given twice in one tag");
      return false;
    }
    copy_texts(node, source.text(), e);
    const std::size_t index = tree.elements.size();
    if (parent != SvgElement::kNone) tree.elements[parent].children.push_back(index);
    tree.elements.push_back(std::move(e));
    std::vector<pugi::xml_node> kids;
    for (pugi::xml_node c = node.first_child(); c; c = c.next_sibling())
      if (c.type() == pugi::node_element) kids.push_back(c);
    for (auto it = kids.rbegin(); it != kids.rend(); ++it) stack.emplace_back(*it, index);
  }
  return true;
}

// XML 1.0 (section 2.1, document ::= prolog element Misc*) refuses what pugixml lets
// through: an element after the root, or text (pugixml drops text outside the root, so
// it is looked for after the file's last markup).
bool nothing_after_root(const pugi::xml_document& doc, const SourceFile& source, Problems& problems) {
  auto refuse = [&](std::size_t offset, const char* what) {
    problems.at(source, offset, "",
                std::string("malformed XML: ") + what +
                    " after the root element's end (a document has one root: put it inside <svg>)");
    return false;
  };
  bool root_seen = false;
  for (pugi::xml_node c = doc.first_child(); c; c = c.next_sibling()) {
    if (c.type() == pugi::node_element && root_seen) return refuse(static_cast<std::size_t>(c.offset_debug()), "an element");
    root_seen = root_seen || c.type() == pugi::node_element;
  }
  const std::string& text = source.text();
  const std::size_t last = text.rfind('>');
  const std::size_t tail = last == std::string::npos ? last : text.find_first_not_of(" \t\r\n", last + 1);
  if (tail != std::string::npos) return refuse(tail, "text");
  return true;
}

}  // namespace

const XmlAttribute* SvgElement::attribute(std::string_view qualified) const {
  for (const XmlAttribute& a : attributes)
    if (a.name == qualified) return &a;
  return nullptr;
}

std::optional<SvgTree> parse_svg_tree(const SourceFile& source, Problems& problems, SvgTreeLimits limits) {
  // XML 1.0 section 2.2 (Char) has no character 0; pugixml reads a NUL as the end of a text.
  if (const std::size_t nul = source.text().find('\0'); nul != std::string::npos) {
    problems.at(source, nul, "", "malformed XML: a NUL byte (character 0, which XML does not allow)");
    return std::nullopt;
  }
  pugi::xml_document doc;
  // parse_default decodes the five entities and character references and skips a
  // DOCTYPE whole: no entity it declares is expanded, no SYSTEM file is read.
  const pugi::xml_parse_result result =
      doc.load_buffer(source.text().data(), source.text().size(), pugi::parse_default, pugi::encoding_utf8);
  if (!result) {
    problems.at(source, static_cast<std::size_t>(result.offset), "",
                std::string("malformed XML: ") + result.description());
    return std::nullopt;
  }
  if (!nothing_after_root(doc, source, problems)) return std::nullopt;
  const pugi::xml_node root = doc.document_element();
  if (local_name(root.name()) != "svg") {
    problems.at(source, static_cast<std::size_t>(root.offset_debug()), "",
                "the root element is " + quoted_input(root.name()) + ", not 'svg'");
    return std::nullopt;
  }
  SvgTree tree;
  if (!copy_tree(root, source, problems, limits, tree)) return std::nullopt;
  return tree;
}

}  // namespace orchid

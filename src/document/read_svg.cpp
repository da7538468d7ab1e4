// The SVG reader's top level: tree, canvas, walk, components with their ids, and the
// operations in <metadata>.
#include "document/read_svg.h"

#include <algorithm>
#include <memory>
#include <set>
#include <string>
#include <utility>
#include <vector>

#include "document/component_rules.h"
#include "document/document_name.h"
#include "document/svg_component.h"
#include "document/svg_metadata_ops.h"
#include "document/svg_tree.h"
#include "document/svg_units.h"
#include "document/svg_walk.h"

namespace orchid {
namespace {

// The document's name: data-orchid-name on the root, or the file's stem.
std::string read_name(const SvgElement& root, const SvgReport& report) {
  if (const XmlAttribute* name = root.attribute("data-orchid-name")) {
    const std::string problem = document_name_problem(name->value);
    if (problem.empty()) return name->value;
    report.at(name->value_offset, "", problem + " in data-orchid-name");
  }
  return name_from_path(report.source.path());
}

// Each part's id: its element's id attribute, or KIND-N (the first N no other part
// uses) when it has none. "" for a part whose id is wrong (with a problem).
std::vector<std::string> part_ids(const SvgWalk& walk, const SvgTree& tree, const SvgReport& report) {
  std::vector<std::string> ids(walk.parts.size());
  std::set<std::string> used;
  for (std::size_t i = 0; i < walk.parts.size(); ++i)
    if (const XmlAttribute* id = tree.elements[walk.parts[i].element].attribute("id")) {
      if (auto problem = component_id_problem("a component's id", id->value); !problem.empty())
        report.at(id->value_offset, "", problem);
      else
        ids[i] = id->value, used.insert(id->value);
    }
  for (std::size_t i = 0; i < walk.parts.size(); ++i) {
    if (tree.elements[walk.parts[i].element].attribute("id")) continue;
    const std::string kind = kind_name(walk.parts[i].kind);
    std::size_t n = 1;
    while (used.count(kind + "-" + std::to_string(n))) ++n;
    ids[i] = kind + "-" + std::to_string(n);
    used.insert(ids[i]);
  }
  return ids;
}

std::vector<Component> components(const SvgWalk& walk, const SvgTree& tree, const SvgReport& report,
                                  const ReadLimits& limits, bool walked) {
  std::vector<Component> out;
  if (walk.parts.size() > limits.max_components) {
    report.at(tree.elements[0].offset, "", "there are " + std::to_string(walk.parts.size()) +
                                               " components, more than the limit of " +
                                               std::to_string(limits.max_components));
    return out;
  }
  const std::vector<std::string> ids = part_ids(walk, tree, report);
  for (std::size_t i = 0; i < walk.parts.size(); ++i) {
    if (ids[i].empty() || walk.parts[i].broken) continue;
    auto c = svg_component(walk.parts[i], tree, ids[i], limits, report);
    if (!c) continue;
    for (const Component& other : out)
      if (other.id == c->id)
        report.at(c->offset, c->id, duplicate_id_problem(c->id, report.source.line_column(other.offset).line));
    out.push_back(std::move(*c));
  }
  if (walk.parts.empty() && walked)
    report.at(tree.elements[0].offset, "", "the drawing has no components: there is nothing to build (draw a closed "
                                           "path, or a group with data-orchid-kind)");
  return out;
}

}  // namespace

bool looks_like_xml(std::string_view text) {
  if (text.substr(0, 3) == "\xEF\xBB\xBF") text.remove_prefix(3);
  const std::size_t first = text.find_first_not_of(" \t\r\n");
  return first != std::string_view::npos && text[first] == '<';
}

std::optional<Document> read_svg(const SourceFile& source, Problems& problems, ReadLimits limits) {
  const std::size_t before = problems.size();
  auto shared = std::make_shared<const SourceFile>(source);
  auto tree = parse_svg_tree(*shared, problems);
  if (!tree) return std::nullopt;
  const SvgReport report{*shared, problems, shared};
  auto canvas = read_svg_canvas(tree->elements[0], report);
  if (!canvas) return std::nullopt;
  SvgWalk walk;
  const bool walked = walk_svg(*tree, *canvas, limits, report, walk);
  // A group that drew nothing (all hidden, or empty) is no part, unless it asked to be one.
  walk.parts.erase(std::remove_if(walk.parts.begin(), walk.parts.end(),
                                  [](const SvgPart& p) { return p.strokes.empty() && !p.kind_given; }),
                   walk.parts.end());
  Document doc;
  doc.source = shared;
  doc.name = read_name(tree->elements[0], report);
  doc.units = canvas->units;
  doc.head = canvas->head;
  doc.components = components(walk, *tree, report, limits, walked);
  if (auto ops = svg_metadata_ops(*tree, walk.metadata, shared, problems, limits)) doc.operations = std::move(*ops);
  if (problems.size() != before) return std::nullopt;
  return doc;
}

}  // namespace orchid

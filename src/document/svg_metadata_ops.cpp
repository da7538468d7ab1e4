// Operations from <metadata>: the JSON text found, blanked around, and read.
#include "document/svg_metadata_ops.h"

#include <string>

#include "document/json_in_svg.h"
#include "document/read_document.h"

namespace orchid {
namespace {

bool starts_json(const std::string& text) {
  const std::size_t first = text.find_first_not_of(" \t\r\n");
  return first != std::string::npos && text[first] == '{';
}

void add_candidates(const SvgElement& e, std::vector<const SvgText*>& out) {
  for (const SvgText& t : e.texts)
    if (starts_json(t.text)) out.push_back(&t);
}

}  // namespace

std::optional<std::vector<Operation>> svg_metadata_ops(const SvgTree& tree, const std::vector<std::size_t>& metadata,
                                                       const std::shared_ptr<const SourceFile>& source,
                                                       Problems& problems, ReadLimits limits) {
  std::vector<const SvgText*> found;
  for (std::size_t m : metadata) {
    add_candidates(tree.elements[m], found);
    for (std::size_t child : tree.elements[m].children) add_candidates(tree.elements[child], found);
  }
  if (found.empty()) return std::vector<Operation>{};
  if (found.size() > 1) {
    const auto first = source->line_column(found[0]->offset);
    problems.at(*source, found[1]->offset, "",
                "a second operations document in <metadata> (the first is at line " + std::to_string(first.line) +
                    "): put every operation in one");
    return std::nullopt;
  }
  const SvgText& json = *found[0];
  auto root = parse_json_in_svg(*source, json.offset, json.end, problems);
  if (!root) return std::nullopt;
  return read_ops_tree(*root, source, problems, limits);
}

}  // namespace orchid

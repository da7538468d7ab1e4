// The "orchid/1" JSON reader, and the "orchid-ops/1" operations file reader: the top
// level of each file, its components and operations read by their own readers.
// Unknown keys are errors, not silently ignored (DESIGN.md section 3), and so is
// anything that is not what the format says.
#include "document/read_document.h"

#include <memory>
#include <utility>

#include "base/quote.h"
#include "document/component_rules.h"
#include "document/document_name.h"
#include "document/field_reader.h"
#include "document/json_tree.h"
#include "document/read_component.h"
#include "document/read_operation.h"
#include "document/read_svg.h"

namespace orchid {
namespace {

// The "name", or else the file's stem, as a name for the glTF root node.
std::string read_name(FieldReader& r, const JsonValue* name) {
  if (name && r.expect(*name, JsonValue::Type::String, "\"name\"")) {
    const std::string problem = document_name_problem(name->string);
    if (problem.empty()) return name->string;
    r.error(name->offset, problem);
  }
  return name_from_path(r.source()->path());
}

// The "units", which also sets the range of the coordinates read after them.
Units read_units(FieldReader& r, const JsonValue& units) {
  Units out = Units::Millimetres;
  if (!r.expect(units, JsonValue::Type::String, "\"units\"")) return out;
  const std::vector<std::pair<std::string, Units>> names = {
      {"mm", Units::Millimetres}, {"cm", Units::Centimetres}, {"m", Units::Metres}, {"px", Units::Pixels}};
  bool found = false;
  for (const auto& [n, u] : names)
    if (units.string == n) out = u, found = true;
  r.set_units(out);
  if (!found)
    r.error(units.offset,
            "unknown units " + quoted_input(units.string, '"') + " (expected \"mm\", \"cm\", \"m\" or \"px\")");
  return out;
}

// The "components", each read well one kept, a duplicate id refused at its second use.
std::vector<Component> read_components(FieldReader& r, const JsonValue& components) {
  std::vector<Component> out;
  if (!r.expect(components, JsonValue::Type::Array, "\"components\"")) return out;
  if (components.items.empty()) r.error(components.offset, "\"components\" is empty: there is nothing to build");
  const std::size_t max = r.limits().max_components;
  if (components.items.size() > max) {
    r.error(components.offset, "there are " + std::to_string(components.items.size()) +
                                   " components, more than the limit of " + std::to_string(max));
    return out;
  }
  for (std::size_t i = 0; i < components.items.size(); ++i) {
    auto c = read_component(r, components.items[i], i);
    if (!c) continue;
    for (const Component& other : out)
      if (other.id == c->id) {
        const auto first = r.source()->line_column(other.offset);
        r.set_component(c->id);
        r.error(components.items[i].offset, duplicate_id_problem(c->id, first.line));
        r.set_component("");
      }
    out.push_back(std::move(*c));
  }
  return out;
}

std::optional<Document> read_root(FieldReader& r, const JsonValue& root) {
  if (!r.expect(root, JsonValue::Type::Object, "an orchid document")) return std::nullopt;
  ObjectKeys keys(r, root, "the document", {"format", "name", "units", "head", "components", "operations"});
  const std::size_t before = r.problem_count();
  Document doc;
  const JsonValue* format = keys.take("format");
  if (!format) {
    r.error(root.offset, "the document needs \"format\": \"orchid/1\"");
  } else if (r.expect(*format, JsonValue::Type::String, "\"format\"") && format->string != "orchid/1") {
    r.error(format->offset,
            "unsupported format " + quoted_input(format->string, '"') + " (this version reads \"orchid/1\")");
  }
  doc.name = read_name(r, keys.take("name"));
  if (const JsonValue* units = keys.take("units")) doc.units = read_units(r, *units);
  if (const JsonValue* head = keys.take("head")) {
    if (auto p = r.point(*head, "\"head\"")) doc.head = *p;
  }
  if (const JsonValue* components = keys.take("components"))
    doc.components = read_components(r, *components);
  else
    r.error(root.offset, "the document needs \"components\"");
  if (const JsonValue* list = keys.take("operations")) doc.operations = read_operations(r, *list);
  keys.finish();
  if (r.problem_count() != before) return std::nullopt;
  return doc;
}

std::optional<std::vector<Operation>> read_ops_root(FieldReader& r, const JsonValue& root) {
  if (!r.expect(root, JsonValue::Type::Object, "an operations file")) return std::nullopt;
  ObjectKeys keys(r, root, "an operations file", {"format", "operations"});
  const std::size_t before = r.problem_count();
  const JsonValue* format = keys.take("format");
  if (!format)
    r.error(root.offset, "an operations file needs \"format\": \"orchid-ops/1\"");
  else if (r.expect(*format, JsonValue::Type::String, "\"format\"") && format->string != "orchid-ops/1")
    r.error(format->offset,
            "unsupported format " + quoted_input(format->string, '"') + " (an operations file is \"orchid-ops/1\")");
  std::vector<Operation> ops;
  if (const JsonValue* list = keys.take("operations"))
    ops = read_operations(r, *list);
  else
    r.error(root.offset, "an operations file needs \"operations\"");
  keys.finish();
  if (r.problem_count() != before) return std::nullopt;
  return ops;
}

// A file saved as UTF-16 (as some Windows tools save SVG) begins with its byte-order mark
// FF FE or FE FF, or, without one, has a zero byte beside its first '<' or '{'.
bool refuse_utf16(const SourceFile& source, Problems& problems) {
  const std::string_view t = source.text();
  const bool bom = t.substr(0, 2) == "\xFF\xFE" || t.substr(0, 2) == "\xFE\xFF";
  const bool zeros = t.size() >= 2 && ((t[0] == '\0' && (t[1] == '<' || t[1] == '{')) ||
                                       (t[1] == '\0' && (t[0] == '<' || t[0] == '{')));
  if (!bom && !zeros) return false;
  problems.at(source, 0, "", "the file is UTF-16, which is not read: save it as UTF-8");
  return true;
}

}  // namespace

std::optional<Document> read_document(const SourceFile& source, Problems& problems, ReadLimits limits) {
  if (source.text().size() > limits.max_file_bytes) {  // a document from memory: load_source checks files
    problems.add({ProblemKind::BadInput, source.path(), 0, 0, "",
                  "the file is " + std::to_string(source.text().size()) + " bytes, more than the limit of " +
                      std::to_string(limits.max_file_bytes)});
    return std::nullopt;
  }
  if (refuse_utf16(source, problems)) return std::nullopt;
  if (looks_like_xml(source.text())) return read_svg(source, problems, limits);
  auto root = parse_json(source, problems);
  if (!root) return std::nullopt;
  auto shared = std::make_shared<const SourceFile>(source);
  FieldReader reader(shared, problems, limits);
  auto doc = read_root(reader, *root);
  if (doc) doc->source = shared;
  return doc;
}

std::optional<std::vector<Operation>> read_ops_tree(const JsonValue& root, std::shared_ptr<const SourceFile> placed_in,
                                                    Problems& problems, ReadLimits limits) {
  FieldReader reader(std::move(placed_in), problems, limits);
  return read_ops_root(reader, root);
}

std::optional<std::vector<Operation>> read_ops_file(const std::string& path, Problems& problems, ReadLimits limits) {
  auto source = load_source(path, limits.max_file_bytes, problems);
  if (!source) return std::nullopt;
  if (refuse_utf16(*source, problems)) return std::nullopt;
  if (looks_like_xml(source->text())) {
    problems.at(*source, 0, "",
                "this is an XML file (an SVG?), but --ops takes a JSON operations file, {\"format\": "
                "\"orchid-ops/1\", \"operations\": [...]}; an SVG drawing keeps its operations in its "
                "<metadata>, read with the drawing itself");
    return std::nullopt;
  }
  auto shared = std::make_shared<const SourceFile>(std::move(*source));
  auto root = parse_json(*shared, problems);
  if (!root) return std::nullopt;
  return read_ops_tree(*root, shared, problems, limits);
}

std::optional<Document> read_document_file(const std::string& path, Problems& problems, ReadLimits limits) {
  auto source = load_source(path, limits.max_file_bytes, problems);
  if (!source) return std::nullopt;
  return read_document(*source, problems, limits);
}

}  // namespace orchid

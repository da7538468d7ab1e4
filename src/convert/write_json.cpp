// The document's keys in the order of DESIGN.md section 3's example; a component's
// identity and fields first, its strokes last (they are long).
#include "convert/write_json.h"

#include "convert/json_format.h"
#include "convert/write_operation.h"
#include "document/color.h"

namespace orchid {
namespace {

std::string field(const char* key, const std::string& value) { return json_string(key) + ": " + value; }

// Detail, layer, snap, material: each only where it differs from what the reader assumes.
std::string common_fields(const Component& c) {
  std::string out;
  if (c.detail) out += ", " + field("detail", json_number(*c.detail));
  if (c.layer != default_layer(c.kind)) out += ", " + field("layer", std::to_string(c.layer));
  if (!c.snap) out += ", " + field("snap", "false");
  if (c.material.color_given)
    out += ", " + field("material", "{" + field("color", json_string(color_to_hex(c.material.color))) + "}");
  return out;
}

std::string stroke_field(const char* key, const Stroke& s) { return field(key, json_points(s.points)); }

// The surface's strokes (and a profile's ripple and depth), after a line break.
std::string surface_fields(const Component& c) {
  const std::string lead = ",\n      ";
  switch (c.surface) {
    case SurfaceKind::ThreeStroke: {
      std::string out = lead + stroke_field("axis", c.axis) + lead + stroke_field("left", c.left) + lead +
                        stroke_field("right", c.right);
      if (!c.modifiers.empty()) out += lead + field("modifiers", modifiers_json(c.modifiers));
      return out;
    }
    case SurfaceKind::Profile: {
      std::string out;
      if (c.ripple_height != 0 || c.ripple_count != 0)
        out += ", " + field("ripple", "{" + field("height", json_number(c.ripple_height)) + ", " +
                                          field("count", std::to_string(c.ripple_count)) + "}");
      if (c.depth != Component{}.depth) out += ", " + field("depth", json_number(c.depth));
      return out + lead + stroke_field("profile", c.profile);
    }
    case SurfaceKind::Cutout:
    case SurfaceKind::Inflated:
      break;
  }
  return lead + stroke_field("outline", c.outline);
}

std::string component_json(const Component& c) {
  return "{" + field("id", json_string(c.id)) + ", " + field("kind", json_string(kind_name(c.kind))) +
         common_fields(c) + surface_fields(c) + "}";
}

}  // namespace

std::string modifiers_json(const std::vector<Modifier>& modifiers) {
  std::string out = "[";
  for (std::size_t i = 0; i < modifiers.size(); ++i) {
    const Modifier& m = modifiers[i];
    out += i ? ", " : "";
    if (m.kind == Modifier::Kind::Along)
      out += "{" + field("along", json_points(m.curve)) + "}";
    else
      out += "{" + field("across", json_number(m.at)) + ", " + field("curve", json_points(m.curve)) + "}";
  }
  return out + "]";
}

std::string write_document_json(const Document& doc) {
  std::string out = "{\n  " + field("format", json_string("orchid/1")) + ", " + field("name", json_string(doc.name)) +
                    ", " + field("units", json_string(units_name(doc.units))) + ", " +
                    field("head", json_point(doc.head)) + ",\n  \"components\": [\n";
  for (std::size_t i = 0; i < doc.components.size(); ++i)
    out += "    " + component_json(doc.components[i]) + (i + 1 < doc.components.size() ? ",\n" : "\n");
  out += "  ]";
  if (!doc.operations.empty()) out += ",\n  " + field("operations", operations_json(doc.operations, "  "));
  return out + "\n}\n";
}

std::string write_ops_json(const std::vector<Operation>& ops) {
  std::string out = "{" + field("format", json_string("orchid-ops/1")) + ", \"operations\": [";
  for (std::size_t i = 0; i < ops.size(); ++i) out += (i ? ", " : "") + operation_json(ops[i]);
  return out + "]}";
}

}  // namespace orchid

// Each operation kind's fields, in the order the README lists them.
#include "convert/write_operation.h"

#include <type_traits>
#include <variant>

#include "convert/json_format.h"

namespace orchid {
namespace {

std::string field(const char* key, const std::string& value) { return json_string(key) + ": " + value; }

std::string fold_fields(const FoldOp& f) {
  std::string out = ", " + field("at", json_point(f.at));
  if (f.angle) out += ", " + field("angle", json_number(*f.angle));
  if (f.drag) out += ", " + field("drag", json_point(*f.drag));
  if (f.arc != FoldOp{}.arc) out += ", " + field("arc", json_number(f.arc));
  if (f.rigidity != FoldOp{}.rigidity) out += ", " + field("rigidity", json_number(f.rigidity));
  if (f.law == FoldLaw::Isometric) out += ", " + field("law", json_string("isometric"));
  return out;
}

std::string crease_fields(const CreaseOp& c) {
  return ", " + field("line", json_points(c.line)) + ", " + field("side", json_point(c.side)) + ", " +
         field("angle", json_number(c.angle));
}

std::string rotate_fields(const RotateOp& r) {
  if (r.trackball)
    return ", " + field("trackball", "{" + field("from", json_point((*r.trackball)[0])) + ", " +
                                         field("to", json_point((*r.trackball)[1])) + "}");
  return ", " + field("yaw", json_number(r.yaw)) + ", " + field("pitch", json_number(r.pitch));
}

}  // namespace

std::string operation_json(const Operation& op) {
  return std::visit(
      [&](const auto& a) -> std::string {
        using T = std::decay_t<decltype(a)>;
        const std::string subject = field("component", json_string(op.component));
        if constexpr (std::is_same_v<T, FoldOp>) return "{\"fold\": {" + subject + fold_fields(a) + "}}";
        if constexpr (std::is_same_v<T, CreaseOp>) return "{\"crease\": {" + subject + crease_fields(a) + "}}";
        if constexpr (std::is_same_v<T, RotateOp>) return "{\"rotate\": {" + subject + rotate_fields(a) + "}}";
        if constexpr (std::is_same_v<T, MirrorOp>)
          return "{\"mirror\": {" + subject + ", " + field("as", json_string(a.as)) + "}}";
        if constexpr (std::is_same_v<T, ArrangeOp>)
          return "{\"arrange\": {" + field("sepal", json_string(op.component)) + ", " +
                 field("petal", json_string(a.petal)) + ", " + field("sepals", json_number(a.sepal_angle)) + ", " +
                 field("petals", json_number(a.petal_angle)) + "}}";
      },
      op.action);
}

std::string operations_json(const std::vector<Operation>& ops, const std::string& indent) {
  if (ops.empty()) return "[]";
  std::string out = "[\n";
  for (std::size_t i = 0; i < ops.size(); ++i)
    out += indent + "  " + operation_json(ops[i]) + (i + 1 < ops.size() ? ",\n" : "\n");
  return out + indent + "]";
}

}  // namespace orchid

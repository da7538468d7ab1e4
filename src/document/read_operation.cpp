// The operation reader: the fold and crease reader (the shapes of a flat layout,
// sculpture paper sections 6.4, 6.5, 7.2 and 9) and the pose reader (rotate, mirror
// and arrange, section 8.3), each kind's fields checked by its own function.
#include "document/read_operation.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <string>
#include <utility>

#include "base/quote.h"
#include "document/format_limits.h"

namespace orchid {
namespace {

// `key`, when there, into `out` if it is a fraction from 0 to 1.
void read_fraction(FieldReader& r, ObjectKeys& keys, const char* key, double& out) {
  if (const JsonValue* x = keys.take(key))
    if (auto f = r.number(*x, std::string("\"") + key + "\"")) {
      if (*f >= 0 && *f <= 1)
        out = *f;
      else
        r.error(x->offset, std::string("\"") + key + "\" must be from 0 to 1");
    }
}

// `key`, when there, into `out` if it is from `lo` to `hi` degrees. Whether it is there.
bool read_degrees(FieldReader& r, ObjectKeys& keys, const char* key, double& out, double lo, double hi) {
  const JsonValue* x = keys.take(key);
  if (!x) return false;
  if (auto deg = r.number(*x, std::string("\"") + key + "\"")) {
    if (*deg >= lo && *deg <= hi)
      out = *deg;
    else
      r.error(x->offset, std::string("\"") + key + "\" must be from " + message_number(lo) + " to " +
                             message_number(hi) + " degrees");
  }
  return true;
}

// A fold's fields but its component and angle (read before, as a crease has them too).
// `before` counts the problems before the operation: the choice of angle or drag is
// checked only when nothing else is wrong.
FoldOp read_fold(FieldReader& r, ObjectKeys& keys, const JsonValue& body, std::optional<double> angle,
                 std::size_t before) {
  FoldOp fold;
  fold.angle = angle;
  if (const JsonValue* at = keys.take("at")) {
    fold.at_offset = at->offset;
    if (auto p = r.point(*at, "\"at\"")) fold.at = *p;
  } else {
    r.error(body.offset, "a fold needs \"at\", the point to pick the foldable area by");
  }
  if (const JsonValue* d = keys.take("drag")) {
    fold.drag_offset = d->offset;
    if (auto p = r.point(*d, "\"drag\"")) fold.drag = *p;
  }
  if (fold.angle.has_value() == fold.drag.has_value() && r.problem_count() == before)
    r.error(body.offset, "a fold needs either \"angle\" or \"drag\" (not both)");
  read_fraction(r, keys, "arc", fold.arc);
  read_fraction(r, keys, "rigidity", fold.rigidity);
  if (const JsonValue* law = keys.take("law")) {
    if (r.expect(*law, JsonValue::Type::String, "\"law\"")) {
      if (law->string == "linear")
        fold.law = FoldLaw::Linear;
      else if (law->string == "isometric")
        fold.law = FoldLaw::Isometric;
      else
        r.error(law->offset, "\"law\" must be \"linear\" or \"isometric\", not " + quoted_input(law->string, '"'));
    }
  }
  return fold;
}

// A crease's line and side, as read_fold.
CreaseOp read_crease(FieldReader& r, ObjectKeys& keys, const JsonValue& body, std::optional<double> angle,
                     std::size_t before) {
  CreaseOp crease;
  if (const JsonValue* line = keys.take("line")) {
    crease.line_offset = line->offset;
    if (auto s = r.stroke(*line, "line")) {
      crease.line = s->points;
      const bool distinct = std::any_of(crease.line.begin(), crease.line.end(),
                                        [&](Vec2 p) { return p != crease.line.front(); });
      if (crease.line.size() > format::kMaxCreaseLinePoints)
        r.error(line->offset, "a crease \"line\" has at most " + std::to_string(format::kMaxCreaseLinePoints) +
                                  " points (it has " + std::to_string(crease.line.size()) + ")");
      else if (crease.line.size() < format::kMinCreaseLinePoints || !distinct)
        r.error(line->offset, "a crease \"line\" needs 2 distinct points");
    }
  } else {
    r.error(body.offset, "a crease needs a \"line\"");
  }
  if (const JsonValue* side = keys.take("side")) {
    crease.side_offset = side->offset;
    if (auto p = r.point(*side, "\"side\"")) crease.side = *p;
  } else {
    r.error(body.offset, "a crease needs a \"side\", a point on the part to lift");
  }
  if (!angle && r.problem_count() == before) r.error(body.offset, "a crease needs an \"angle\"");
  crease.angle = angle.value_or(0);
  return crease;
}

// fold and crease: the shapes of a part's flat layout.
std::optional<Operation> read_shaping(FieldReader& r, const JsonMember& m, std::size_t offset, std::size_t index) {
  const std::size_t before = r.problem_count();
  Operation op;
  op.source = r.source();
  op.offset = offset;
  const bool is_fold = m.key == "fold";
  const JsonValue& body = m.value;
  if (!r.expect(body, JsonValue::Type::Object, "\"" + m.key + "\"")) return std::nullopt;
  ObjectKeys keys(r, body, "a " + m.key,
                  is_fold ? std::vector<std::string>{"component", "at", "angle", "drag", "arc", "rigidity", "law"}
                          : std::vector<std::string>{"component", "line", "side", "angle"});
  if (const JsonValue* c = keys.take("component")) {
    if (r.expect(*c, JsonValue::Type::String, "\"component\""))
      op.component = c->string, op.component_offset = c->offset;
  } else {
    r.error(body.offset, "operation " + std::to_string(index) + " needs the \"component\" it applies to");
  }
  r.set_component(op.component);
  std::optional<double> angle;
  if (const JsonValue* a = keys.take("angle")) {
    if (auto deg = r.number(*a, "\"angle\"")) {
      if (std::fabs(*deg) <= format::kMaxTurnDegrees)
        angle = *deg;
      else
        r.error(a->offset, "\"angle\" must be between " + message_number(-format::kMaxTurnDegrees) + " and " +
                               message_number(format::kMaxTurnDegrees) + " degrees");
    }
  }
  if (is_fold)
    op.action = read_fold(r, keys, body, angle, before);
  else
    op.action = read_crease(r, keys, body, angle, before);
  keys.finish();
  r.set_component("");
  if (r.problem_count() != before) return std::nullopt;
  return op;
}

// A rotate's yaw and pitch, or its trackball drag.
RotateOp read_rotate(FieldReader& r, ObjectKeys& keys, const JsonValue& body) {
  RotateOp rotate;
  const bool yaw = read_degrees(r, keys, "yaw", rotate.yaw, -format::kMaxTurnDegrees, format::kMaxTurnDegrees);
  const bool pitch = read_degrees(r, keys, "pitch", rotate.pitch, -format::kMaxTurnDegrees, format::kMaxTurnDegrees);
  const JsonValue* t = keys.take("trackball");
  if (!t) {
    if (!yaw && !pitch) r.error(body.offset, "a rotate needs \"yaw\", \"pitch\" (degrees) or a \"trackball\" drag");
    return rotate;
  }
  if (yaw || pitch) r.error(t->offset, "a rotate is either \"yaw\" and \"pitch\" or a \"trackball\", not both");
  if (!r.expect(*t, JsonValue::Type::Object, "\"trackball\"")) return rotate;
  ObjectKeys tk(r, *t, "a trackball", {"from", "to"});
  std::optional<Vec2> ends[2];
  const char* names[2] = {"from", "to"};
  for (int i = 0; i < 2; ++i) {
    if (const JsonValue* p = tk.take(names[i]))
      ends[i] = r.point(*p, std::string("\"") + names[i] + "\"");
    else
      r.error(t->offset, std::string("a trackball needs \"") + names[i] + "\", a point on the canvas");
  }
  tk.finish();
  if (ends[0] && ends[1]) rotate.trackball = std::array<Vec2, 2>{*ends[0], *ends[1]};
  return rotate;
}

MirrorOp read_mirror(FieldReader& r, ObjectKeys& keys, const JsonValue& body) {
  MirrorOp mirror;
  if (const JsonValue* as = keys.take("as")) {
    mirror.as_offset = as->offset;
    if (auto id = r.component_id(*as, "\"as\"")) mirror.as = *id;
  } else {
    r.error(body.offset, "a mirror needs \"as\", the id of the mirrored copy");
  }
  return mirror;
}

ArrangeOp read_arrange(FieldReader& r, ObjectKeys& keys, const JsonValue& body) {
  ArrangeOp arrange;
  if (const JsonValue* p = keys.take("petal")) {
    if (auto id = r.component_id(*p, "\"petal\"")) arrange.petal = *id, arrange.petal_offset = p->offset;
  } else {
    r.error(body.offset, "an arrange needs the \"petal\" to place beside the sepals");
  }
  read_degrees(r, keys, "sepals", arrange.sepal_angle, 0, format::kMaxArrangeDegrees);
  read_degrees(r, keys, "petals", arrange.petal_angle, 0, format::kMaxArrangeDegrees);
  return arrange;
}

// rotate, mirror and arrange: poses about the head (sculpture paper section 8.3).
std::optional<Operation> read_pose(FieldReader& r, const JsonMember& m, std::size_t index) {
  const std::size_t before = r.problem_count();
  Operation op;
  op.source = r.source();
  op.offset = m.key_offset;
  const bool is_rotate = m.key == "rotate", is_mirror = m.key == "mirror", is_arrange = !is_rotate && !is_mirror;
  const JsonValue& body = m.value;
  if (!r.expect(body, JsonValue::Type::Object, "\"" + m.key + "\"")) return std::nullopt;
  const std::vector<std::string> allowed = is_rotate
                                               ? std::vector<std::string>{"component", "yaw", "pitch", "trackball"}
                                           : is_mirror ? std::vector<std::string>{"component", "as"}
                                                       : std::vector<std::string>{"sepal", "petal", "sepals", "petals"};
  ObjectKeys keys(r, body, (is_arrange ? "an " : "a ") + m.key, allowed);
  const char* subject = is_arrange ? "sepal" : "component";
  if (const JsonValue* c = keys.take(subject)) {
    if (auto id = r.component_id(*c, std::string("\"") + subject + "\""))
      op.component = *id, op.component_offset = c->offset;
  } else {
    r.error(body.offset, "operation " + std::to_string(index) + " needs the \"" + subject + "\" it applies to");
  }
  r.set_component(op.component);
  if (is_rotate)
    op.action = read_rotate(r, keys, body);
  else if (is_mirror)
    op.action = read_mirror(r, keys, body);
  else
    op.action = read_arrange(r, keys, body);
  keys.finish();
  r.set_component("");
  if (r.problem_count() != before) return std::nullopt;
  return op;
}

}  // namespace

std::optional<Operation> read_operation(FieldReader& r, const JsonValue& v, std::size_t index) {
  r.set_component("");
  if (!r.expect(v, JsonValue::Type::Object, "an operation")) return std::nullopt;
  if (v.members.size() != 1) {
    r.error(v.offset,
            "an operation is an object with one key: \"fold\", \"crease\", \"rotate\", \"mirror\" or \"arrange\"");
    return std::nullopt;
  }
  const JsonMember& m = v.members[0];
  if (m.key == "rotate" || m.key == "mirror" || m.key == "arrange") return read_pose(r, m, index);
  if (m.key == "fold" || m.key == "crease") return read_shaping(r, m, v.offset, index);
  r.error(m.key_offset, "unknown operation " + quoted_input(m.key, '"') +
                            " (expected \"fold\", \"crease\", \"rotate\", \"mirror\" or \"arrange\")");
  return std::nullopt;
}

std::vector<Operation> read_operations(FieldReader& r, const JsonValue& v) {
  std::vector<Operation> out;
  if (!r.expect(v, JsonValue::Type::Array, "\"operations\"")) return out;
  const std::size_t max = r.limits().max_operations;
  if (v.items.size() > max) {  // the command's work budget (base/budget.h), before any is read
    r.error(v.offset, "there are " + std::to_string(v.items.size()) + " operations, more than the budget of " +
                          std::to_string(max) + " for one command");
    return out;
  }
  for (std::size_t i = 0; i < v.items.size(); ++i)
    if (auto op = read_operation(r, v.items[i], i)) out.push_back(std::move(*op));
  return out;
}

}  // namespace orchid

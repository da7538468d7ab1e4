// The field reader: type, range and key checks on parsed JSON values, each problem
// placed at its value.
#include "document/field_reader.h"

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "base/quote.h"
#include "document/component_rules.h"

namespace orchid {
namespace {

std::size_t edit_distance(const std::string& a, const std::string& b) {
  std::vector<std::size_t> row(b.size() + 1);
  for (std::size_t j = 0; j <= b.size(); ++j) row[j] = j;
  for (std::size_t i = 1; i <= a.size(); ++i) {
    std::size_t diagonal = row[0];
    row[0] = i;
    for (std::size_t j = 1; j <= b.size(); ++j) {
      const std::size_t up = row[j];
      row[j] = std::min({row[j] + 1, row[j - 1] + 1, diagonal + (a[i - 1] != b[j - 1])});
      diagonal = up;
    }
  }
  return row[b.size()];
}

std::string quoted_list(const std::vector<std::string>& names) {
  std::string out;
  for (std::size_t i = 0; i < names.size(); ++i) out += (i ? ", " : "") + ("\"" + names[i] + "\"");
  return out;
}

}  // namespace

FieldReader::FieldReader(std::shared_ptr<const SourceFile> source, Problems& problems, ReadLimits limits)
    : shared_(std::move(source)), problems_(problems), limits_(limits) {}

void FieldReader::set_units(Units units) { units_ = units; }

void FieldReader::error(std::size_t offset, std::string message) {
  problems_.at(*shared_, offset, component_, std::move(message));
}

bool FieldReader::expect(const JsonValue& v, JsonValue::Type type, const std::string& what) {
  if (v.type == type) return true;
  error(v.offset, what + " must be " + json_type_name(type) + ", not " + json_type_name(v.type));
  return false;
}

std::optional<double> FieldReader::number(const JsonValue& v, const std::string& what) {
  if (!expect(v, JsonValue::Type::Number, what)) return std::nullopt;
  if (!std::isfinite(v.number)) {
    error(v.offset, what + " is out of range (not a finite number)");
    return std::nullopt;
  }
  return v.number;
}

std::optional<double> FieldReader::coordinate(const JsonValue& v, const std::string& what) {
  auto x = number(v, what);
  if (!x) return x;
  if (auto problem = coordinate_problem(what, *x, units_); !problem.empty()) {
    error(v.offset, problem);
    return std::nullopt;
  }
  return x;
}

std::optional<Vec2> FieldReader::point(const JsonValue& v, const std::string& what) {
  if (!expect(v, JsonValue::Type::Array, what)) return std::nullopt;
  if (v.items.size() != 2) {
    error(v.offset, what + " must be a point [x, y], not " + std::to_string(v.items.size()) + " numbers");
    return std::nullopt;
  }
  auto x = coordinate(v.items[0], what + " x"), y = coordinate(v.items[1], what + " y");
  if (!x || !y) return std::nullopt;
  return Vec2{*x, *y};
}

std::optional<Stroke> FieldReader::stroke(const JsonValue& v, const std::string& what) {
  if (!expect(v, JsonValue::Type::Array, "\"" + what + "\"")) return std::nullopt;
  if (v.items.size() > limits_.max_stroke_points) {
    error(v.offset, "\"" + what + "\" has " + std::to_string(v.items.size()) + " points, more than the limit of " +
                        std::to_string(limits_.max_stroke_points));
    return std::nullopt;
  }
  Stroke s;
  s.offset = v.offset;
  bool ok = true;
  for (std::size_t i = 0; i < v.items.size(); ++i) {
    auto p = point(v.items[i], "point " + std::to_string(i) + " of \"" + what + "\"");
    if (!p) {
      ok = false;
      if (problems_.size() > 50) break;  // one broken stroke should not flood the terminal
      continue;
    }
    s.points.push_back(*p);
    s.point_offsets.push_back(v.items[i].offset);
  }
  if (!ok) return std::nullopt;
  return s;
}

std::optional<Color> FieldReader::color(const JsonValue& v) {
  if (!expect(v, JsonValue::Type::String, "\"color\"")) return std::nullopt;
  auto c = color_from_hex(v.string);
  if (!c) error(v.offset, color_problem("\"color\"", v.string));
  return c;
}

std::optional<std::string> FieldReader::component_id(const JsonValue& v, const std::string& what) {
  if (!expect(v, JsonValue::Type::String, what)) return std::nullopt;
  if (auto problem = component_id_problem(what, v.string); !problem.empty()) {
    error(v.offset, problem);
    return std::nullopt;
  }
  return v.string;
}

void FieldReader::not_yet(const JsonValue* v, const std::string& feature) {
  if (v) error(v->offset, feature + " is not supported by this version of orchidc yet");
}

ObjectKeys::ObjectKeys(FieldReader& r, const JsonValue& object, std::string where, std::vector<std::string> known)
    : r_(r), object_(object), where_(std::move(where)), known_(std::move(known)), used_(object.members.size()) {}

const JsonValue* ObjectKeys::take(const std::string& key) {
  for (std::size_t i = 0; i < object_.members.size(); ++i)
    if (object_.members[i].key == key) {
      used_[i] = true;
      return &object_.members[i].value;
    }
  return nullptr;
}

void ObjectKeys::finish() {
  for (std::size_t i = 0; i < object_.members.size(); ++i) {
    if (used_[i]) continue;
    const JsonMember& m = object_.members[i];
    const auto best = closest_key(m.key, known_);
    r_.error(m.key_offset,
             "unknown key " + quoted_input(m.key, '"') + " in " + where_ +
                 (best ? " (did you mean \"" + *best + "\"?)" : " (expected one of " + quoted_list(known_) + ")"));
  }
}

std::optional<std::string> closest_key(const std::string& key, const std::vector<std::string>& known) {
  std::optional<std::string> best;
  std::size_t best_distance = 3;
  for (const std::string& k : known) {
    // The distance is at least the difference in length: a long key costs nothing.
    if (std::max(key.size(), k.size()) - std::min(key.size(), k.size()) >= best_distance) continue;
    const std::size_t d = edit_distance(key, k);
    if (d < best_distance) best_distance = d, best = k;
  }
  return best;
}

}  // namespace orchid

// Reading the fields of a parsed JSON file by the format's rules: each value's type,
// range and place, and the keys of each object, where an unknown key is an error that
// suggests the known key nearest it (DESIGN.md section 3). Every problem goes to
// `problems` at its file, line and column, in the component being read.
#pragma once

#include <cstddef>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "document/color.h"
#include "document/json_tree.h"
#include "document/read_limits.h"
#include "base/problems.h"
#include "document/stroke.h"
#include "document/units.h"
#include "geometry/vec.h"

namespace orchid {

class FieldReader {
 public:
  FieldReader(std::shared_ptr<const SourceFile> source, Problems& problems, ReadLimits limits);

  const std::shared_ptr<const SourceFile>& source() const { return shared_; }
  const ReadLimits& limits() const { return limits_; }
  // Problems so far, kept and dropped: a reader counts before and after a part to tell
  // whether the part read well.
  std::size_t problem_count() const { return problems_.size(); }
  // The component later problems are in: its id, "components[i]" before it has one, or
  // "" for none.
  void set_component(std::string id) { component_ = std::move(id); }
  // The units coordinates are in, for coordinate()'s range.
  void set_units(Units units);

  // A BadInput problem at a byte offset of the file, in the current component.
  void error(std::size_t offset, std::string message);
  // Whether `v` is of `type`; if not, a problem "WHAT must be TYPE, not TYPE".
  bool expect(const JsonValue& v, JsonValue::Type type, const std::string& what);
  // A finite number.
  std::optional<double> number(const JsonValue& v, const std::string& what);
  // A canvas coordinate: finite, and within a kilometre of the origin, which keeps every
  // product in the geometry finite and every position representable in glTF's floats.
  std::optional<double> coordinate(const JsonValue& v, const std::string& what);
  // A point [x, y] of two coordinates.
  std::optional<Vec2> point(const JsonValue& v, const std::string& what);
  // The stroke under key `what`: an array of points, at most limits().max_stroke_points.
  std::optional<Stroke> stroke(const JsonValue& v, const std::string& what);
  // A "color": "#rrggbb" or "#rgb", as linear RGB.
  std::optional<Color> color(const JsonValue& v);
  // A string that is a valid component id (is_component_id).
  std::optional<std::string> component_id(const JsonValue& v, const std::string& what);
  // A problem at `v`, when it is there, saying `feature` is not supported yet.
  void not_yet(const JsonValue* v, const std::string& feature);

 private:
  std::shared_ptr<const SourceFile> shared_;
  Problems& problems_;
  ReadLimits limits_;
  std::string component_;
  Units units_ = Units::Millimetres;
};

// The keys of one object: take() each known one, then finish() reports the rest as
// unknown "in WHERE", suggesting the nearest known key or listing them all.
class ObjectKeys {
 public:
  ObjectKeys(FieldReader& r, const JsonValue& object, std::string where, std::vector<std::string> known);
  // The value of `key`, marked as used; nullptr when the object has no such key.
  const JsonValue* take(const std::string& key);
  // A problem for each key not taken, in the order of the file.
  void finish();

 private:
  FieldReader& r_;
  const JsonValue& object_;
  std::string where_;
  std::vector<std::string> known_;
  std::vector<bool> used_;
};

// The known key nearest `key` for "did you mean": the first of those at the smallest
// edit distance, if that is under 3; nullopt when none is so near.
std::optional<std::string> closest_key(const std::string& key, const std::vector<std::string>& known);

}  // namespace orchid

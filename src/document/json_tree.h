// JSON values that remember where they stand in their file, so that every problem
// can be reported at its line and column. Parsed with nlohmann-json's SAX interface.
#pragma once

#include <cstddef>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "base/budget.h"
#include "base/problems.h"

namespace orchid {

struct JsonMember;

struct JsonValue {
  enum class Type { Null, Bool, Number, String, Array, Object };
  Type type = Type::Null;
  bool boolean = false;
  double number = 0;       // may be infinite (1e999): the reader refuses it where it knows the component
  bool integral = false;  // the number was written without fraction or exponent
  std::string string;
  std::vector<JsonValue> items;     // Array
  std::vector<JsonMember> members;  // Object, in file order
  std::size_t offset = 0;           // byte offset of the value's first character

  const JsonValue* find(std::string_view key) const;
};

struct JsonMember {
  std::string key;
  std::size_t key_offset = 0;
  JsonValue value;
};

// The name of a type for messages: "a number", "an object", ...
const char* json_type_name(JsonValue::Type type);

struct JsonLimits {
  std::size_t max_depth = budget::kJsonDepth;    // nesting of arrays and objects
  std::size_t max_values = budget::kJsonValues;  // every number, string, array... (a point is 3)
};

// Parses the whole of `source`. On failure adds a problem with its place (syntax
// errors, duplicate keys, too deep, too many values) and returns nullopt. Numbers too
// large for a double are kept as infinities, for the reader to refuse in context.
std::optional<JsonValue> parse_json(const SourceFile& source, Problems& problems, JsonLimits limits = {});

// Parses `text`, a JSON text that stands at offset `base` of `placed_in` (its bytes there,
// or a decoding of them of the same length): offsets and problems are placed in
// `placed_in`, and the cost is that of `text` alone.
std::optional<JsonValue> parse_json(const SourceFile& placed_in, std::string_view text, std::size_t base,
                                    Problems& problems, JsonLimits limits = {});

}  // namespace orchid

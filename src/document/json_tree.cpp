// A located JSON tree from nlohmann-json's SAX events. The parser reports no positions
// to a SAX handler, so the input iterator counts the bytes it hands over; a value
// starts at the first byte after the previous event that is not white space, ',' or
// ':' (the lexer reads at most one byte past a number, which is always one of those
// or a closing bracket, which raises its own event).
#include "document/json_tree.h"

#include <cmath>
#include <iterator>
#include <unordered_set>

#include <nlohmann/json.hpp>

namespace orchid {

const JsonValue* JsonValue::find(std::string_view key) const {
  for (const JsonMember& m : members)
    if (m.key == key) return &m.value;
  return nullptr;
}

const char* json_type_name(JsonValue::Type type) {
  switch (type) {
    case JsonValue::Type::Null: return "null";
    case JsonValue::Type::Bool: return "a boolean";
    case JsonValue::Type::Number: return "a number";
    case JsonValue::Type::String: return "a string";
    case JsonValue::Type::Array: return "an array";
    case JsonValue::Type::Object: return "an object";
  }
  return "a value";
}

namespace {

// A char iterator that counts how far the parser has read.
class CountingIterator {
 public:
  using iterator_category = std::input_iterator_tag;
  using value_type = char;
  using difference_type = std::ptrdiff_t;
  using pointer = const char*;
  using reference = const char&;

  CountingIterator(const char* p, std::size_t* count) : p_(p), count_(count) {}
  reference operator*() const { return *p_; }
  CountingIterator& operator++() {
    ++p_;
    ++*count_;
    return *this;
  }
  CountingIterator operator++(int) {
    CountingIterator old = *this;
    ++*this;
    return old;
  }
  friend bool operator==(const CountingIterator& a, const CountingIterator& b) { return a.p_ == b.p_; }
  friend bool operator!=(const CountingIterator& a, const CountingIterator& b) { return a.p_ != b.p_; }

 private:
  const char* p_;
  std::size_t* count_;
};

class TreeBuilder {
 public:
  using json = nlohmann::json;

  TreeBuilder(const SourceFile& source, Problems& problems, JsonLimits limits, const std::size_t* consumed)
      : source_(source), problems_(problems), limits_(limits), consumed_(consumed) {}

  std::optional<JsonValue> result() { return done_ ? std::optional<JsonValue>(std::move(root_)) : std::nullopt; }

  bool null() { return value(JsonValue{}); }
  bool boolean(bool b) {
    JsonValue v;
    v.type = JsonValue::Type::Bool;
    v.boolean = b;
    return value(std::move(v));
  }
  bool number_integer(json::number_integer_t n) { return number(static_cast<double>(n), true); }
  bool number_unsigned(json::number_unsigned_t n) { return number(static_cast<double>(n), true); }
  bool number_float(json::number_float_t x, const std::string& /*text*/) { return number(x, false); }
  bool string(std::string& s) {
    JsonValue v;
    v.type = JsonValue::Type::String;
    v.string = std::move(s);
    return value(std::move(v));
  }
  bool binary(json::binary_t& /*b*/) { return fail(start(), "binary values are not JSON"); }
  bool start_object(std::size_t /*n*/) { return open(JsonValue::Type::Object); }
  bool key(std::string& k) {
    const std::size_t at = start();
    if (!keys_.back().insert(k).second) {
      const JsonValue& object = *stack_.back();
      for (const JsonMember& m : object.members)
        if (m.key == k) {
          const auto first = source_.line_column(m.key_offset);
          return fail(at, "duplicate key \"" + k + "\" (first at line " + std::to_string(first.line) + ", column " +
                              std::to_string(first.column) + ")");
        }
    }
    pending_key_ = std::move(k);
    pending_key_offset_ = at;
    mark();
    return true;
  }
  bool end_object() { return close(); }
  bool start_array(std::size_t /*n*/) { return open(JsonValue::Type::Array); }
  bool end_array() { return close(); }
  bool parse_error(std::size_t position, const std::string& token, const nlohmann::detail::exception& ex) {
    if (ex.id == 406) {  // out_of_range.406: a number too large for a double, such as 1e999
      // Kept as an infinity so that the reader can say which component it is in. The
      // parser stops here, though, so this can only be reported as it stands.
      return fail(start(), "number out of range (not a finite double): " + token);
    }
    // "[json.exception.parse_error.101] parse error at line 1, column 5: syntax error ..."
    std::string what = ex.what();
    if (auto bracket = what.find("] "); what.rfind("[json.exception", 0) == 0 && bracket != std::string::npos)
      what = what.substr(bracket + 2);
    if (auto colon = what.find(": "); what.rfind("parse error", 0) == 0 && colon != std::string::npos)
      what = what.substr(colon + 2);
    fail(position > 0 ? position - 1 : 0, "invalid JSON: " + what);
    return false;
  }

 private:
  // Byte offset where the token that raised the current event starts.
  std::size_t start() const {
    const std::string& text = source_.text();
    std::size_t i = last_;
    while (i < text.size() && (text[i] == ' ' || text[i] == '\t' || text[i] == '\n' || text[i] == '\r' ||
                               text[i] == ',' || text[i] == ':'))
      ++i;
    return i;
  }
  void mark() { last_ = *consumed_; }

  bool fail(std::size_t offset, std::string message) {
    problems_.at(source_, offset, "", std::move(message));
    failed_ = true;
    return false;
  }

  bool number(double x, bool integral) {
    const std::size_t at = start();
    JsonValue v;
    v.type = JsonValue::Type::Number;
    v.number = x;
    v.integral = integral;
    v.offset = at;
    return place(std::move(v));
  }

  bool value(JsonValue v) {
    v.offset = start();
    return place(std::move(v));
  }

  // Adds a finished scalar (or opened container) to its parent, returns false on error.
  bool place(JsonValue v) {
    mark();
    if (++values_ > limits_.max_values)
      return fail(v.offset, "more than " + std::to_string(limits_.max_values) + " values in one document");
    if (stack_.empty()) {
      root_ = std::move(v);
      done_ = root_.type != JsonValue::Type::Array && root_.type != JsonValue::Type::Object;
      return true;
    }
    JsonValue& parent = *stack_.back();
    if (parent.type == JsonValue::Type::Array) {
      parent.items.push_back(std::move(v));
    } else {
      parent.members.push_back({std::move(pending_key_), pending_key_offset_, std::move(v)});
    }
    return true;
  }

  bool open(JsonValue::Type type) {
    if (stack_.size() >= limits_.max_depth)
      return fail(start(), "nested more than " + std::to_string(limits_.max_depth) + " levels deep");
    JsonValue v;
    v.type = type;
    v.offset = start();
    if (!place(std::move(v))) return false;
    keys_.emplace_back();
    if (stack_.empty()) {
      stack_.push_back(&root_);
    } else {
      JsonValue& parent = *stack_.back();
      stack_.push_back(parent.type == JsonValue::Type::Array ? &parent.items.back() : &parent.members.back().value);
    }
    return true;
  }

  bool close() {
    mark();
    stack_.pop_back();
    keys_.pop_back();
    if (stack_.empty()) done_ = true;
    return true;
  }

  const SourceFile& source_;
  Problems& problems_;
  JsonLimits limits_;
  const std::size_t* consumed_;
  std::size_t last_ = 0;
  // Pointers into the tree under construction: only the innermost container grows,
  // so the pointers to its ancestors stay valid.
  std::vector<JsonValue*> stack_;
  std::vector<std::unordered_set<std::string>> keys_;  // the keys of each open container, for duplicates
  std::size_t values_ = 0;
  JsonValue root_;
  std::string pending_key_;
  std::size_t pending_key_offset_ = 0;
  bool done_ = false, failed_ = false;
};

}  // namespace

std::optional<JsonValue> parse_json(const SourceFile& source, Problems& problems, JsonLimits limits) {
  const std::string& text = source.text();
  std::size_t consumed = 0;
  TreeBuilder builder(source, problems, limits, &consumed);
  CountingIterator first(text.data(), &consumed), last(text.data() + text.size(), &consumed);
  const std::size_t before = problems.size();
  const bool ok = nlohmann::json::sax_parse(first, last, &builder);
  if (!ok) {
    if (problems.size() == before) problems.at(source, consumed, "", "invalid JSON");
    return std::nullopt;
  }
  return builder.result();
}

}  // namespace orchid

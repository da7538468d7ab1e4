// A located JSON tree from nlohmann-json's SAX events. The parser reports no positions
// to a SAX handler, so the input iterator counts the bytes it hands over; a value
// starts at the first byte after the previous event that is not white space, ',' or
// ':' (the lexer reads at most one byte past a number, which is always one of those
// or a closing bracket, which raises its own event).
#include "document/json_tree.h"

#include <cmath>
#include <iterator>
#include <memory>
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

// Builds the tree bottom up: the children of every open container wait on one shared
// stack (items_ or members_) and move, when it closes, into a vector of exactly their
// number. No vector grows by doubling and no value is moved twice, which keeps a
// document of a million small values to one allocation per container.
class TreeBuilder {
 public:
  using json = nlohmann::json;

  TreeBuilder(const SourceFile& placed_in, std::string_view text, std::size_t base, Problems& problems,
              JsonLimits limits, const std::size_t* consumed)
      : source_(placed_in), text_(text), base_(base), problems_(problems), limits_(limits), consumed_(consumed) {}

  std::optional<JsonValue> result() { return done_ ? std::optional<JsonValue>(std::move(root_)) : std::nullopt; }

  bool null() { return scalar(JsonValue{}); }
  bool boolean(bool b) {
    JsonValue v;
    v.type = JsonValue::Type::Bool;
    v.boolean = b;
    return scalar(std::move(v));
  }
  bool number_integer(json::number_integer_t n) { return number(static_cast<double>(n), true); }
  bool number_unsigned(json::number_unsigned_t n) { return number(static_cast<double>(n), true); }
  bool number_float(json::number_float_t x, const std::string& /*text*/) { return number(x, false); }
  bool string(std::string& s) {
    JsonValue v;
    v.type = JsonValue::Type::String;
    v.string = std::move(s);
    return scalar(std::move(v));
  }
  bool binary(json::binary_t& /*b*/) { return fail(start(), "binary values are not JSON"); }
  bool start_object(std::size_t /*n*/) { return open(JsonValue::Type::Object); }
  bool key(std::string& k) {
    const std::size_t at = start();
    if (const JsonMember* first = find_member(k)) {
      const auto place = source_.line_column(first->key_offset);
      return fail(at, "duplicate key \"" + k + "\" (first at line " + std::to_string(place.line) + ", column " +
                          std::to_string(place.column) + ")");
    }
    Frame& f = frames_.back();
    if (f.keys) f.keys->insert(k);
    members_.push_back({std::move(k), at, JsonValue{}});
    if (!f.keys && members_.size() - f.first >= kLinearKeys) {
      f.keys = std::make_unique<std::unordered_set<std::string>>();
      for (std::size_t i = f.first; i < members_.size(); ++i) f.keys->insert(members_[i].key);
    }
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
    fail(base_ + (position > 0 ? position - 1 : 0), "invalid JSON: " + what);
    return false;
  }

 private:
  // Up to this many keys an object's duplicates are found by a scan, past it by a set.
  static constexpr std::size_t kLinearKeys = 16;

  // An open container: the value itself (type and offset), where its children begin on
  // their stack, and the set of its keys once it has many.
  struct Frame {
    JsonValue value;
    std::size_t first = 0;
    std::unique_ptr<std::unordered_set<std::string>> keys;
  };

  // Byte offset (in the file placed in) where the token that raised the current event starts.
  std::size_t start() const {
    std::size_t i = last_;
    while (i < text_.size() && (text_[i] == ' ' || text_[i] == '\t' || text_[i] == '\n' || text_[i] == '\r' ||
                                text_[i] == ',' || text_[i] == ':'))
      ++i;
    return base_ + i;
  }
  void mark() { last_ = *consumed_; }

  bool fail(std::size_t offset, std::string message) {
    problems_.at(source_, offset, "", std::move(message));
    return false;
  }

  const JsonMember* find_member(const std::string& k) const {
    const Frame& f = frames_.back();
    if (f.keys && !f.keys->count(k)) return nullptr;
    for (std::size_t i = f.first; i < members_.size(); ++i)
      if (members_[i].key == k) return &members_[i];
    return nullptr;
  }

  bool number(double x, bool integral) {
    JsonValue v;
    v.type = JsonValue::Type::Number;
    v.number = x;
    v.integral = integral;
    return scalar(std::move(v));
  }

  bool scalar(JsonValue v) {
    v.offset = start();
    mark();
    if (!count(v.offset)) return false;
    place(std::move(v));
    return true;
  }

  bool count(std::size_t offset) {
    if (++values_ > limits_.max_values)
      return fail(offset, "more than " + std::to_string(limits_.max_values) + " values in one document");
    return true;
  }

  // Hands a finished value to the container it is in (its key already waits there).
  void place(JsonValue v) {
    if (frames_.empty()) {
      root_ = std::move(v);
      done_ = true;
    } else if (frames_.back().value.type == JsonValue::Type::Array) {
      items_.push_back(std::move(v));
    } else {
      members_.back().value = std::move(v);
    }
  }

  bool open(JsonValue::Type type) {
    const std::size_t at = start();
    mark();
    if (frames_.size() >= limits_.max_depth)
      return fail(at, "nested more than " + std::to_string(limits_.max_depth) + " levels deep");
    if (!count(at)) return false;
    Frame f;
    f.value.type = type;
    f.value.offset = at;
    f.first = type == JsonValue::Type::Array ? items_.size() : members_.size();
    frames_.push_back(std::move(f));
    return true;
  }

  bool close() {
    mark();
    Frame f = std::move(frames_.back());
    frames_.pop_back();
    if (f.value.type == JsonValue::Type::Array) {
      f.value.items.assign(std::make_move_iterator(items_.begin() + static_cast<std::ptrdiff_t>(f.first)),
                           std::make_move_iterator(items_.end()));
      items_.resize(f.first);
    } else {
      f.value.members.assign(std::make_move_iterator(members_.begin() + static_cast<std::ptrdiff_t>(f.first)),
                             std::make_move_iterator(members_.end()));
      members_.resize(f.first);
    }
    place(std::move(f.value));
    return true;
  }

  const SourceFile& source_;
  std::string_view text_;  // the bytes parsed, from offset base_ of source_ on
  std::size_t base_;
  Problems& problems_;
  JsonLimits limits_;
  const std::size_t* consumed_;
  std::size_t last_ = 0;
  std::vector<Frame> frames_;         // the open containers, outermost first
  std::vector<JsonValue> items_;      // children of the open arrays
  std::vector<JsonMember> members_;   // members of the open objects
  std::size_t values_ = 0;
  JsonValue root_;
  bool done_ = false;
};

}  // namespace

std::optional<JsonValue> parse_json(const SourceFile& source, Problems& problems, JsonLimits limits) {
  return parse_json(source, source.text(), 0, problems, limits);
}

std::optional<JsonValue> parse_json(const SourceFile& placed_in, std::string_view text, std::size_t base,
                                    Problems& problems, JsonLimits limits) {
  std::size_t consumed = 0;
  TreeBuilder builder(placed_in, text, base, problems, limits, &consumed);
  CountingIterator first(text.data(), &consumed), last(text.data() + text.size(), &consumed);
  const std::size_t before = problems.size();
  const bool ok = nlohmann::json::sax_parse(first, last, &builder);
  if (!ok) {
    if (problems.size() == before) problems.at(placed_in, base + consumed, "", "invalid JSON");
    return std::nullopt;
  }
  return builder.result();
}

}  // namespace orchid

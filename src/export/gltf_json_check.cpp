// Counting a glTF's JSON values and their nesting with nlohmann's SAX parser, which
// builds nothing and stops at the first value past a limit.
#include "export/gltf_json_check.h"

#include <cstdint>

#include <nlohmann/json.hpp>

namespace orchid {
namespace {

class Measure : public nlohmann::json_sax<nlohmann::json> {
 public:
  explicit Measure(const GltfJsonLimits& limits) : limits_(limits) {}
  std::string refusal;

  bool null() override { return scalar(); }
  bool boolean(bool) override { return scalar(); }
  bool number_integer(number_integer_t n) override { return count(n < 0 ? 0 : static_cast<std::uint64_t>(n)) && scalar(); }
  bool number_unsigned(number_unsigned_t n) override { return count(n) && scalar(); }
  bool number_float(number_float_t, const string_t&) override { return scalar(); }
  bool string(string_t& s) override {
    if (in_accessor() && key_ == "type") type_ = s;
    return scalar();
  }
  bool binary(binary_t&) override { return scalar(); }
  bool start_object(std::size_t) override { return open(); }
  bool key(string_t& k) override {
    if (depth_ == 1) in_nodes_ = k == "nodes", in_accessors_ = k == "accessors";
    if (depth_ == 3) key_ = k;
    return true;
  }
  bool end_object() override { return end_accessor() && (--depth_, true); }
  bool start_array(std::size_t) override { return open(); }
  bool end_array() override { return --depth_, true; }
  bool parse_error(std::size_t, const std::string&, const nlohmann::detail::exception&) override { return false; }

 private:
  bool scalar() { return element() && value(); }
  // Counts the elements of the top-level "nodes" array, so that 100k nodes are refused
  // here, before tinygltf spends its time on them.
  bool element() {
    if (!in_nodes_ || depth_ != 2 || ++nodes_ <= limits_.max_nodes) return true;
    refusal = "the glTF has more than " + std::to_string(limits_.max_nodes) + " nodes, the limit";
    return false;
  }
  bool value() {
    if (++values_ <= limits_.max_values) return true;
    refusal = "the glTF's JSON has more than " + std::to_string(limits_.max_values) + " values, the limit";
    return false;
  }
  bool in_accessor() const { return in_accessors_ && depth_ == 3; }
  bool count(std::uint64_t n) {
    if (in_accessor() && key_ == "count") count_ = n;
    return true;
  }
  // An accessor of positions or indices longer than what may be read in all is refused
  // here, before tinygltf copies the buffers it would be read from.
  bool end_accessor() {
    if (!in_accessor()) return true;
    const std::uint64_t count = count_;
    const std::string type = type_;
    count_ = 0, type_.clear(), key_.clear();
    const std::size_t accessor = accessors_++;
    const bool positions = type == "VEC3";
    const std::size_t limit = positions ? limits_.max_vertices : limits_.max_indices;
    if ((!positions && type != "SCALAR") || count <= limit) return true;
    refusal = "the glTF has more than " + std::to_string(limit) + (positions ? " vertices" : " indices") +
              ", the limit (accessor " + std::to_string(accessor) + " alone has " + std::to_string(count) + ")";
    return false;
  }
  bool open() {
    if (!element()) return false;
    if (++depth_ > limits_.max_depth) {
      refusal = "the glTF's JSON nests arrays and objects more than " + std::to_string(limits_.max_depth) +
                " deep, the limit";
      return false;
    }
    return value();
  }
  const GltfJsonLimits& limits_;
  std::size_t values_ = 0, depth_ = 0, nodes_ = 0, accessors_ = 0;
  bool in_nodes_ = false, in_accessors_ = false;
  std::string key_, type_;  // in the accessor being read: its last key, its type
  std::uint64_t count_ = 0;
};

}  // namespace

std::string gltf_json_refusal(const char* json, std::size_t size, const GltfJsonLimits& limits) {
  Measure measure(limits);
  nlohmann::json::sax_parse(json, json + size, &measure, nlohmann::json::input_format_t::json, false);
  return measure.refusal;
}

}  // namespace orchid

// Counting a glTF's JSON values and their nesting with nlohmann's SAX parser, which
// builds nothing and stops at the first value past a limit.
#include "export/gltf_json_check.h"

#include <nlohmann/json.hpp>

namespace orchid {
namespace {

class Measure : public nlohmann::json_sax<nlohmann::json> {
 public:
  explicit Measure(const GltfJsonLimits& limits) : limits_(limits) {}
  std::string refusal;

  bool null() override { return scalar(); }
  bool boolean(bool) override { return scalar(); }
  bool number_integer(number_integer_t) override { return scalar(); }
  bool number_unsigned(number_unsigned_t) override { return scalar(); }
  bool number_float(number_float_t, const string_t&) override { return scalar(); }
  bool string(string_t&) override { return scalar(); }
  bool binary(binary_t&) override { return scalar(); }
  bool start_object(std::size_t) override { return open(); }
  bool key(string_t& k) override {
    if (depth_ == 1) in_nodes_ = k == "nodes";
    return true;
  }
  bool end_object() override { return --depth_, true; }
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
  std::size_t values_ = 0, depth_ = 0, nodes_ = 0;
  bool in_nodes_ = false;
};

}  // namespace

std::string gltf_json_refusal(const char* json, std::size_t size, const GltfJsonLimits& limits) {
  Measure measure(limits);
  nlohmann::json::sax_parse(json, json + size, &measure, nlohmann::json::input_format_t::json, false);
  return measure.refusal;
}

}  // namespace orchid

// The JSON Schema `orchidc schema` prints: JSON, about both formats, and with the same
// limits and names as the reader and the document model.
// GCC 12 warns, falsely, that std::regex's own std::function members "may be used
// uninitialized" when it compiles <regex> with -O2 and the sanitizers (the ASan pass of
// scripts/test, where warnings are errors). The warning is inside libstdc++, not here.
#if defined(__GNUC__) && !defined(__clang__)
#pragma GCC diagnostic ignored "-Wmaybe-uninitialized"
#endif
#include "document/schema.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <regex>
#include <string>

#include <nlohmann/json.hpp>

#include "document/document.h"
#include "document/format_limits.h"
#include "document/read_document.h"

namespace orchid {
namespace {

nlohmann::json schema() { return nlohmann::json::parse(json_schema()); }

// One of the schema's definitions (a copy: the schema itself is a temporary).
nlohmann::json defs(const nlohmann::json& s, const char* name) { return s.at("$defs").at(name); }

// A one-component document, with `component_extra` added to the component's keys and
// `document_extra` to the document's.
bool reader_accepts(const std::string& component_extra, const std::string& document_extra = "") {
  Problems problems;
  const std::string text = R"({"format": "orchid/1", )" + document_extra +
                           R"( "components": [{"id": "a", "kind": "cutout", )" + component_extra +
                           R"( "outline": [[0, 0], [10, 0], [10, 10], [0, 10]]}]})";
  return read_document(SourceFile("f.json", text), problems).has_value();
}

TEST(JsonSchema, IsJsonOfDraft2020) {
  const nlohmann::json s = schema();
  EXPECT_EQ(s.at("$schema"), "https://json-schema.org/draft/2020-12/schema");
  EXPECT_EQ(json_schema().back(), '\n');  // the embedded file whole, up to its last line
}

TEST(JsonSchema, NamesTheDocumentAndTheOperationsFormats) {
  const nlohmann::json s = schema();
  ASSERT_EQ(s.at("oneOf").size(), 2u);
  EXPECT_EQ(s.at("oneOf")[0].at("$ref"), "#/$defs/document");
  EXPECT_EQ(s.at("oneOf")[1].at("$ref"), "#/$defs/operations_file");
  EXPECT_EQ(defs(s, "document").at("properties").at("format").at("const"), "orchid/1");
  EXPECT_EQ(defs(s, "operations_file").at("properties").at("format").at("const"), "orchid-ops/1");
}

TEST(JsonSchema, AllowsAsManyComponentsAsTheReader) {
  const nlohmann::json components = defs(schema(), "document").at("properties").at("components");
  EXPECT_EQ(components.at("maxItems").get<std::size_t>(), ReadLimits{}.max_components);
  EXPECT_EQ(components.at("minItems"), 1);
}

TEST(JsonSchema, HasTheUnitsAndKindsOfTheDocumentModel) {
  const nlohmann::json s = schema();
  const nlohmann::json units = defs(s, "document").at("properties").at("units").at("enum");
  ASSERT_EQ(units.size(), 4u);
  for (Units u : {Units::Millimetres, Units::Centimetres, Units::Metres, Units::Pixels})
    EXPECT_NE(std::find(units.begin(), units.end(), units_name(u)), units.end()) << units_name(u);
  const nlohmann::json kinds = defs(s, "component").at("properties").at("kind").at("enum");
  ASSERT_EQ(kinds.size(), 5u);
  for (ComponentKind k : {ComponentKind::Sepal, ComponentKind::Petal, ComponentKind::Labellum, ComponentKind::Column,
                          ComponentKind::Cutout})
    EXPECT_NE(std::find(kinds.begin(), kinds.end(), kind_name(k)), kinds.end()) << kind_name(k);
}

TEST(JsonSchema, IdPatternIsTheReadersRule) {
  const std::regex pattern(defs(schema(), "id").at("pattern").get<std::string>());
  for (const std::string& id : {std::string("dorsal-sepal"), std::string("p_2"), std::string(64, 'x'),
                                std::string(65, 'x'), std::string(""), std::string("a b"), std::string("a.b")})
    EXPECT_EQ(std::regex_match(id, pattern), is_component_id(id)) << "'" << id << "'";
}

TEST(JsonSchema, ArrangeIdsLeaveRoomForTheCopiesSuffixes) {
  // arrange copies SEPAL-left, SEPAL-right and PETAL-mirror: each copy's id must still be an id.
  const nlohmann::json arrange = defs(schema(), "operation").at("properties").at("arrange").at("properties");
  const auto sepal = arrange.at("sepal").at("maxLength").get<std::size_t>();
  const auto petal = arrange.at("petal").at("maxLength").get<std::size_t>();
  EXPECT_TRUE(is_component_id(std::string(sepal, 's') + "-right"));
  EXPECT_FALSE(is_component_id(std::string(sepal + 1, 's') + "-right"));
  EXPECT_TRUE(is_component_id(std::string(petal, 'p') + "-mirror"));
  EXPECT_FALSE(is_component_id(std::string(petal + 1, 'p') + "-mirror"));
}

TEST(JsonSchema, LayerRangeIsTheReaders) {
  const nlohmann::json layer = defs(schema(), "component").at("properties").at("layer");
  const int lo = layer.at("minimum"), hi = layer.at("maximum");
  EXPECT_EQ(lo, 0);
  EXPECT_TRUE(reader_accepts("\"layer\": " + std::to_string(lo) + ","));
  EXPECT_TRUE(reader_accepts("\"layer\": " + std::to_string(hi) + ","));
  EXPECT_FALSE(reader_accepts("\"layer\": " + std::to_string(hi + 1) + ","));
  EXPECT_FALSE(reader_accepts("\"layer\": -1,"));
}

TEST(JsonSchema, NameLengthIsTheReaders) {
  const nlohmann::json name = defs(schema(), "document").at("properties").at("name");
  const auto longest = name.at("maxLength").get<std::size_t>();
  EXPECT_TRUE(reader_accepts("", "\"name\": \"" + std::string(longest, 'n') + "\","));
  EXPECT_FALSE(reader_accepts("", "\"name\": \"" + std::string(longest + 1, 'n') + "\","));
  EXPECT_FALSE(reader_accepts("", "\"name\": \"\","));
}

TEST(JsonSchema, FillsEveryPlaceholderWithTheReadersOwnLimit) {
  EXPECT_EQ(json_schema().find('@'), std::string_view::npos);
  const nlohmann::json s = schema();
  const nlohmann::json component = defs(s, "component").at("properties");
  EXPECT_EQ(component.at("ripple").at("properties").at("count").at("maximum"), format::kMaxRippleCount);
  EXPECT_EQ(component.at("layer").at("maximum"), format::kMaxLayer);
  EXPECT_EQ(component.at("profile").at("minItems"), format::kMinProfilePoints);
  EXPECT_EQ(defs(s, "document").at("properties").at("name").at("maxLength"), format::kMaxNameChars);
  EXPECT_EQ(defs(s, "stroke").at("maxItems").get<std::size_t>(), ReadLimits{}.max_stroke_points);
  const nlohmann::json fold = defs(s, "operation").at("properties").at("fold").at("properties");
  EXPECT_EQ(fold.at("angle").at("minimum"), -format::kMaxTurnDegrees);
  EXPECT_EQ(fold.at("angle").at("maximum"), format::kMaxTurnDegrees);
  const nlohmann::json x = defs(s, "across_point").at("prefixItems")[0];
  EXPECT_EQ(x.at("minimum"), format::kAcrossMinX);
  EXPECT_EQ(x.at("maximum"), format::kAcrossMaxX);
  const nlohmann::json t = defs(s, "along_point").at("prefixItems")[0];
  EXPECT_EQ(t.at("minimum"), format::kAlongMinT);
  EXPECT_EQ(t.at("maximum"), format::kAlongMaxT);
}

TEST(JsonSchema, RippleCountIsTheReaders) {
  const int hi = defs(schema(), "component").at("properties").at("ripple").at("properties").at("count").at("maximum");
  auto lip = [&](int count) {
    Problems p;
    return read_document(SourceFile("f.json", R"({"format": "orchid/1", "components": [{"id": "l", "kind": "labellum",
        "profile": [[-8, -3], [0, -20], [8, -3]], "ripple": {"height": 1, "count": )" + std::to_string(count) + "}}]}"),
                         p)
        .has_value();
  };
  EXPECT_TRUE(lip(hi));
  EXPECT_FALSE(lip(hi + 1));
}

}  // namespace
}  // namespace orchid

// The names operations use and the copies they make, checked in order.
#include "flower/part_names.h"

#include <gtest/gtest.h>

#include "documents.h"

namespace orchid {
namespace {

using test::kLobes;
using test::kParts;
using test::only;

bool says(const Problem& p, const std::string& words) {
  if (p.message.find(words) != std::string::npos) return true;
  ADD_FAILURE() << "\"" << p.message << "\" does not say \"" << words << "\"";
  return false;
}

TEST(PartNames, RefuseAnUnknownComponentAtItsPlace) {
  const Problem p = only(kLobes, R"({"fold": {"component": "x", "at": [15, 0], "angle": 30}})");
  EXPECT_TRUE(says(p, "no component 'x'"));
  EXPECT_EQ(p.line, 5u);
}

TEST(PartNames, ReportWhatCannotBeNamedWhereItIsAsked) {
  EXPECT_TRUE(says(only(kParts, R"({"mirror": {"component": "s", "as": "p"}})"), "already a component 'p'"));
  EXPECT_TRUE(says(only(kParts, R"({"mirror": {"component": "s", "as": "t"}}, {"fold": {"component": "t", "at": [10, 2], "angle": 9}})"),
                   "'t' is a copy of 's'"));
  EXPECT_TRUE(says(only(kParts, R"({"mirror": {"component": "s", "as": "t"}}, {"fold": {"component": "s", "at": [10, 2], "angle": 9}})"),
                   "list its folds and creases before"));
  EXPECT_TRUE(says(only(kParts, R"({"rotate": {"component": "u", "yaw": 9}})"), "no component 'u'"));
  EXPECT_TRUE(says(only(kParts, R"({"arrange": {"sepal": "s", "petal": "q"}})"), "no component 'q'"));
  EXPECT_TRUE(says(only(kParts, R"({"arrange": {"sepal": "s", "petal": "s"}})"), "two different parts"));
  EXPECT_TRUE(says(only(kParts, R"({"mirror": {"component": "p", "as": "s-right"}}, {"arrange": {"sepal": "s", "petal": "p"}})"),
                   "an arrange names its copies 's-left', 's-right' and 'p-mirror', but there is already"));
  const std::string long_id(63, 'x');
  EXPECT_TRUE(says(only(kParts, R"({"mirror": {"component": "p", "as": ")" + long_id + R"("}}, {"arrange": {"sepal": "s", "petal": ")" +
                                    long_id + R"("}})"),
                   "longer than an id may be"));
  // Names a copy makes can be used after it, not before.
  Problems problems;
  EXPECT_TRUE(test::with_ops(kParts, R"({"mirror": {"component": "lip", "as": "lip2"}}, {"rotate": {"component": "lip2", "yaw": 5}})",
                             problems));
  EXPECT_TRUE(says(only(kParts, R"({"rotate": {"component": "lip2", "yaw": 5}}, {"mirror": {"component": "lip", "as": "lip2"}})"),
                   "no component 'lip2'"));
}

TEST(PartNames, RefuseASecondCopyUnderAnIdAlreadyTaken) {
  const Problem p = only(kParts, R"({"mirror": {"component": "s", "as": "t"}}, {"mirror": {"component": "p", "as": "t"}})");
  EXPECT_TRUE(says(p, "there is already a component 't'"));
  EXPECT_EQ(p.line, 5u);
}

TEST(PartNames, ListTheCopiesAfterTheComponentsWithTheirSourceAndLayer) {
  Problems problems;
  auto doc = test::read(std::string(kParts) + R"({"mirror": {"component": "s", "as": "s2"}},
    {"arrange": {"sepal": "s2", "petal": "p"}}]})", problems);
  ASSERT_TRUE(doc);
  std::vector<const Operation*> all;
  for (const Operation& op : doc->operations) all.push_back(&op);
  const auto names = check_names(*doc, all, problems);
  ASSERT_TRUE(names) << format_problem(problems.list().at(0));
  std::vector<std::string> ids;
  for (const auto& [id, origin] : names->parts) ids.push_back(id);
  EXPECT_EQ(ids, (std::vector<std::string>{"s", "p", "lip", "s2", "s2-left", "s2-right", "p-mirror"}));
  const Origin& left = names->parts[names->index.at("s2-left")].second;
  EXPECT_EQ(left.source, "s");  // a copy of a copy comes from the component
  EXPECT_EQ(left.made_by, &doc->operations[1]);
  EXPECT_EQ(left.layer, doc->components[0].layer);
  EXPECT_EQ(names->parts[0].second.made_by, nullptr);
}

}  // namespace
}  // namespace orchid

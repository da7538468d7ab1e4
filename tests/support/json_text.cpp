// JSON texts for the readers' unit tests.
#include "json_text.h"

#include <gtest/gtest.h>

namespace orchid::test {

JsonText::JsonText(const std::string& text, ReadLimits limits)
    : source(std::make_shared<const SourceFile>("test.json", text)),
      root(parse_json(*source, problems).value_or(JsonValue{})),
      reader(source, problems, limits) {
  if (!problems.empty()) ADD_FAILURE() << "not JSON: " << format_problem(problems.list()[0]);
}

std::string JsonText::only_problem() const {
  EXPECT_EQ(problems.size(), 1u);
  return problems.size() == 1 ? format_problem(problems.list()[0]) : "";
}

}  // namespace orchid::test

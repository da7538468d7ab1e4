// A JSON text parsed for a reader's unit test, with a FieldReader over it.
#pragma once

#include <memory>
#include <string>

#include "document/field_reader.h"
#include "document/json_tree.h"
#include "base/problems.h"

namespace orchid::test {

// `text` parsed as "test.json"; a test failure, and `root` a null value, when it is
// not JSON.
struct JsonText {
  explicit JsonText(const std::string& text, ReadLimits limits = {});
  // The one problem so far, formatted ("" and a test failure unless there is exactly one).
  std::string only_problem() const;

  std::shared_ptr<const SourceFile> source;
  Problems problems;
  JsonValue root;
  FieldReader reader;
};

}  // namespace orchid::test

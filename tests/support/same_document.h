// Whether two Documents are the same document: every field a reader fills but the
// source offsets, compared exactly (the writers' round trips keep every double).
#pragma once

#include "document/document.h"

namespace orchid::test {

// A test failure for each field of `b` that differs from `a`'s.
void expect_same_document(const Document& a, const Document& b);

}  // namespace orchid::test

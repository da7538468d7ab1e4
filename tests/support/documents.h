// Documents for tests that build whole flowers: read from their text and built, some
// left open at their "operations" list for each test to add its own.
#pragma once

#include <optional>
#include <string>

#include "base/problems.h"
#include "document/document.h"
#include "flower/flower.h"

namespace orchid::test {

// A body, a neck, a lobe, a narrower neck and a small lobe: two nested foldable areas
// (the cutout "t", unsnapped). Open at its operations.
extern const char* const kLobes;

// Two outlines either side of the head (1, 2), the sepal "s" on its right and the petal
// "p" on its left, and the labellum "lip" from its profile. Open at its operations.
extern const char* const kParts;

// The document `text` (a file "f.json"), or nullopt with its problems.
std::optional<Document> read(const std::string& text, Problems& problems);

// The flower of the document `text`, or nullopt with its problems.
std::optional<Flower> build(const std::string& text, Problems& problems);

// The flower of `open` (a document ending inside its "operations" list) with `ops`, the
// list and the document then closed.
std::optional<Flower> with_ops(const std::string& open, const std::string& ops, Problems& problems);

// The one problem the document `text` gives, failing the test unless its build fails
// with exactly one (an empty Problem if none). Every problem is printed, for the test's
// log.
Problem only(const std::string& text);

// The one problem reading `text` gives, as only(text) does for building it.
Problem only_read(const std::string& text);

// The one problem `open` with `ops` gives, as only(text) does.
Problem only(const std::string& open, const std::string& ops);

// The part of `flower` named `id`, failing the test if there is none.
const Part& part_named(const Flower& flower, const std::string& id);

}  // namespace orchid::test

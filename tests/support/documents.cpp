// Documents read and built for tests, and the two shared ones.
#include "documents.h"

#include <gtest/gtest.h>

#include <iostream>

#include "document/read_document.h"

namespace orchid::test {

const char* const kLobes = R"({"format": "orchid/1", "components": [
  {"id": "t", "kind": "cutout", "detail": 0.8, "snap": false,
   "outline": [[-20,-10],[0,-10],[0,-1.5],[4,-1.5],[4,-4],[14,-4],[14,-1],[18,-1],[18,-2.5],[23,-2.5],
               [23,2.5],[18,2.5],[18,1],[14,1],[14,4],[4,4],[4,1.5],[0,1.5],[0,10],[-20,10]]}],
 "operations": [)";

const char* const kParts = R"({"format": "orchid/1", "head": [1, 2], "components": [
  {"id": "s", "kind": "sepal", "detail": 1, "outline": [[4, -1], [14, 0], [20, 3], [14, 6], [5, 4]]},
  {"id": "p", "kind": "petal", "detail": 1, "outline": [[-3, -2], [-16, -3], [-22, 1], [-12, 5], [-2, 1]]},
  {"id": "lip", "kind": "labellum", "profile": [[-4, -1], [-4, -7], [0, -9], [4, -7], [4, -1]]}],
  "operations": [)";

std::optional<Document> read(const std::string& text, Problems& problems) {
  return read_document(SourceFile("f.json", text), problems);
}

std::optional<Flower> build(const std::string& text, Problems& problems) {
  auto doc = read(text, problems);
  if (!doc) return std::nullopt;
  return build_flower(*doc, problems);
}

std::optional<Flower> with_ops(const std::string& open, const std::string& ops, Problems& problems) {
  return build(open + ops + "]}", problems);
}

namespace {

// The one problem of a failed step, failing the test unless there is exactly one.
Problem the_one(const Problems& problems) {
  EXPECT_EQ(problems.size(), 1u);
  for (const Problem& p : problems.list()) std::cerr << format_problem(p) << "\n";
  return problems.empty() ? Problem{} : problems.list()[0];
}

}  // namespace

Problem only(const std::string& text) {
  Problems problems;
  EXPECT_FALSE(build(text, problems).has_value());
  return the_one(problems);
}

Problem only_read(const std::string& text) {
  Problems problems;
  EXPECT_FALSE(read(text, problems).has_value());
  return the_one(problems);
}

Problem only(const std::string& open, const std::string& ops) { return only(open + ops + "]}"); }

const Part& part_named(const Flower& flower, const std::string& id) {
  for (const Part& p : flower.parts)
    if (p.id == id) return p;
  ADD_FAILURE() << "no part " << id;
  return flower.parts.at(0);
}

}  // namespace orchid::test

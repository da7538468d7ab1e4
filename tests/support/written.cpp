#include "written.h"

#include <gtest/gtest.h>

namespace orchid::test {

std::string written_gltf(const Flower& flower, GltfContainer container) {
  Problems problems;
  auto bytes = write_gltf(flower, container, problems);
  if (!bytes) {
    ADD_FAILURE() << "write_gltf failed: " << (problems.empty() ? "" : format_problem(problems.list()[0]));
    return {};
  }
  return *bytes;
}

}  // namespace orchid::test

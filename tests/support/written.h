// What the writers write, for tests that only need the bytes: a failure is a test failure.
#pragma once

#include <string>

#include "export/gltf_writer.h"

namespace orchid::test {

std::string written_gltf(const Flower& flower, GltfContainer container);

}  // namespace orchid::test

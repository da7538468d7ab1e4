// Invariants of a triangulated cutout, as gtest assertions.
#pragma once

#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <vector>

#include "geometry/mesh.h"

namespace orchid::test {

// Every triangle counter-clockwise with positive area, every ring edge used by exactly
// one triangle (on its left), every other edge by exactly two with opposite
// orientations, all vertices used, and V - E + F = 1: a manifold disk.
::testing::AssertionResult is_manifold_disk(const FlatMesh& mesh);

double total_area(const FlatMesh& mesh);

// The smallest interior angle of any triangle, in degrees.
double min_angle_degrees(const FlatMesh& mesh);

// The mesh's positions, sorted: as they are, or as the mirror about the vertical line
// x = mirror_x sees them.
std::vector<std::array<double, 3>> sorted_positions(const Mesh3& mesh, double mirror_x = NAN);

}  // namespace orchid::test

// Whether an outline is simple, by CGAL (implemented in cgal/cgal.cpp, the one
// translation unit that includes CGAL). DESIGN.md section 2: a self-crossing outline
// is detected and reported, never triangulated.
#pragma once

#include <vector>

#include "geometry/vec.h"

namespace orchid {

// CGAL::is_simple_2 on the ring: no two edges meet except neighbours at their shared
// point. O(n log n).
bool ring_is_simple(const std::vector<Vec2>& ring);

}  // namespace orchid

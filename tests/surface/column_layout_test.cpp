// Rules of the column's layout: the ring first, a collar just inside it, well-shaped
// triangles.
#include "surface/column_layout.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <variant>

#include "column_shapes.h"
#include "geometry/polyline.h"
#include "preprocess/outline.h"

namespace orchid {
namespace {

using test::Shape;
using test::shapes;

TEST(ColumnLayout, RunsACollarJustInsideTheRingWithWellShapedTriangles) {
  for (const Shape& shape : shapes()) {
    auto prepared = prepare_outline(shape.outline, shape.spacing);
    const PreparedOutline& p = std::get<PreparedOutline>(prepared);
    const FlatMesh flat = column_layout(p.ring, p.spacing);
    ASSERT_EQ(flat.boundary_count, p.ring.size()) << shape.name;
    // Most ring vertices have a collar point within half a spacing of them.
    std::size_t collared = 0;
    for (std::size_t i = 0; i < p.ring.size(); ++i)
      for (std::size_t j = p.ring.size(); j < flat.vertices.size(); ++j)
        if (distance(flat.vertices[i], flat.vertices[j]) < 0.5 * p.spacing) {
          ++collared;
          break;
        }
    EXPECT_GT(collared, 3 * p.ring.size() / 4) << shape.name;
    double smallest = 180;
    for (const Triangle& t : flat.triangles)
      for (int k = 0; k < 3; ++k) {
        const Vec2 a = flat.vertices[t[k]], b = flat.vertices[t[(k + 1) % 3]], c = flat.vertices[t[(k + 2) % 3]];
        smallest =
            std::min(smallest, std::acos(std::clamp(dot(b - a, c - a) / (length(b - a) * length(c - a)), -1.0, 1.0)) *
                                   180 / M_PI);
      }
    EXPECT_GT(smallest, 10) << shape.name;
  }
}

TEST(ColumnLayout, KeepsTheRingFirstAndEveryOtherPointInsideIt) {
  for (const Shape& shape : shapes()) {
    SCOPED_TRACE(shape.name);
    const PreparedOutline p = std::get<PreparedOutline>(prepare_outline(shape.outline, shape.spacing));
    const FlatMesh flat = column_layout(p.ring, p.spacing);
    ASSERT_GT(flat.vertices.size(), p.ring.size());
    EXPECT_TRUE(std::equal(p.ring.begin(), p.ring.end(), flat.vertices.begin()));
    for (std::size_t i = p.ring.size(); i < flat.vertices.size(); ++i) {
      EXPECT_TRUE(point_in_ring(p.ring, flat.vertices[i])) << "vertex " << i;
      double nearest = INFINITY;
      for (std::size_t k = 0; k < p.ring.size(); ++k)
        nearest = std::min(nearest, distance_to_segment(flat.vertices[i], p.ring[k], p.ring[(k + 1) % p.ring.size()]));
      EXPECT_GE(nearest, 0.75 * 0.4 * p.spacing) << "vertex " << i;  // the collar's own clearance
    }
  }
}

}  // namespace
}  // namespace orchid

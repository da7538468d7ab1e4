// Flooding a part's mesh from an area's stretch of the ring, up to its axis.
#include "sculpt/mesh_flood.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <set>

#include "documents.h"

namespace orchid {
namespace {

// The lobes' cutout as built, unfolded.
Part lobes() {
  Problems problems;
  auto flower = test::with_ops(test::kLobes, "", problems);
  EXPECT_TRUE(flower);
  return flower ? flower->parts[0] : Part{};
}

TEST(VerticesIn, NeverCrossTheAxisAndTheTwoSidesCoverTheMesh) {
  const Part part = lobes();
  const FlatMesh& flat = part.flat;
  const VertexNeighbours next = vertex_neighbours(flat.triangles, flat.vertices.size());
  std::size_t sides = 0;
  for (std::size_t a = 0; a < part.analysis.axes.size(); ++a) {
    const FoldAxis& axis = part.analysis.axes[a];
    const Vec2 along = axis.to - axis.from;
    std::vector<char> either(flat.vertices.size(), 0);
    for (const FoldableArea& area : part.analysis.areas) {
      if (area.axis != static_cast<int>(a) || area.whole) continue;
      const std::vector<char> in = vertices_in(flat, next, area, axis.from, axis.to);
      double lo = 0, hi = 0;  // the signed distances of its vertices from the axis line
      std::size_t count = 0;
      for (std::size_t i = 0; i < in.size(); ++i) {
        if (!in[i]) continue;
        const double d = cross(along, flat.vertices[i] - axis.from) / length(along);
        lo = std::min(lo, d), hi = std::max(hi, d);
        either[i] = 1;
        ++count;
      }
      EXPECT_GT(count, 0u) << "axis " << a;
      EXPECT_TRUE(lo > -1e-9 || hi < 1e-9) << "axis " << a << ": from " << lo << " to " << hi;
      ++sides;
    }
    EXPECT_TRUE(std::all_of(either.begin(), either.end(), [](char c) { return c; })) << "axis " << a;
  }
  EXPECT_GE(sides, 4u);  // two necks, two sides each
}

TEST(VerticesIn, HoldsEveryVertexForTheWholePart) {
  const Part part = lobes();
  FoldableArea whole;
  whole.whole = true;
  const std::vector<char> in = vertices_in(part.flat, vertex_neighbours(part.flat.triangles, part.flat.vertices.size()), whole, {0, 0}, {1, 0});
  EXPECT_EQ(in.size(), part.flat.vertices.size());
  EXPECT_TRUE(std::all_of(in.begin(), in.end(), [](char c) { return c; }));
}

TEST(VerticesIn, HoldsTheVerticesStrictlyBeyondTheLineForTheDefaultSide) {
  const Part part = lobes();
  FoldableArea side;
  side.side = 1;  // left of the line upward: x < 5
  const std::vector<char> in = vertices_in(part.flat, vertex_neighbours(part.flat.triangles, part.flat.vertices.size()), side, {5, -20}, {5, 20});
  std::size_t held = 0;
  for (std::size_t i = 0; i < in.size(); ++i) {
    EXPECT_EQ(static_cast<bool>(in[i]), part.flat.vertices[i].x < 5) << i;
    held += in[i];
  }
  EXPECT_GT(held, 0u);
  EXPECT_LT(held, in.size());
}

}  // namespace
}  // namespace orchid

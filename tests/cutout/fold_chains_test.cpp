// Rules of the chains of the pruned triangulation (sculpture paper section 6.2).
#include "cutout/fold_chains.h"

#include <gtest/gtest.h>

#include "cutout_shapes.h"

namespace orchid {
namespace {

struct Chained {
  TeddyTriangulation teddy;
  std::vector<FoldChain> chains;
};

Chained chain(const std::vector<Vec2>& ring) {
  Chained c{teddy_triangulation(ring), {}};
  c.chains = fold_chains(c.teddy, triangle_dual(c.teddy.mesh));
  return c;
}

bool is_edge_of(const FlatMesh& m, std::uint32_t t, std::pair<std::uint32_t, std::uint32_t> e) {
  for (int k = 0; k < 3; ++k)
    if (triangle_edge(m, t, k) == e) return true;
  return false;
}

TEST(FoldChains, RunFromEachJunctionOfAnHAlongEveryBranch) {
  const Chained c = chain(test::prepared(test::h_shape(), 0.7));
  ASSERT_EQ(test::count_class(c.teddy, TriangleClass::Junction, true), 2u);
  ASSERT_EQ(c.chains.size(), 6u);  // three from each junction
  std::size_t to_terminals = 0, corridors = 0;
  for (const FoldChain& ch : c.chains) {
    EXPECT_EQ(c.teddy.reclassified[ch.begin], TriangleClass::Junction);
    EXPECT_TRUE(is_edge_of(c.teddy.mesh, ch.begin, ch.edges.front()));  // it starts across begin's edge
    if (c.teddy.reclassified[ch.end] == TriangleClass::Terminal) ++to_terminals;
    if (c.teddy.reclassified[ch.end] == TriangleClass::Junction) ++corridors;
  }
  EXPECT_EQ(to_terminals, 4u);  // the H's four arms
  EXPECT_EQ(corridors, 2u);     // the bar, once from each end
}

TEST(FoldChains, ListACorridorFromBothEndsWithTheSameEdgesReversed) {
  const Chained c = chain(test::prepared(test::h_shape(), 0.7));
  std::vector<const FoldChain*> corridor;
  for (const FoldChain& ch : c.chains)
    if (c.teddy.reclassified[ch.end] == TriangleClass::Junction) corridor.push_back(&ch);
  ASSERT_EQ(corridor.size(), 2u);
  EXPECT_EQ(corridor[0]->begin, corridor[1]->end);
  EXPECT_EQ(corridor[0]->end, corridor[1]->begin);
  ASSERT_EQ(corridor[0]->edges.size(), corridor[1]->edges.size());
  const std::size_t n = corridor[0]->edges.size();
  for (std::size_t i = 0; i < n; ++i) {
    const auto [u, v] = corridor[0]->edges[i];
    const auto [p, q] = corridor[1]->edges[n - 1 - i];
    EXPECT_TRUE((u == p && v == q) || (u == q && v == p)) << "edge " << i;
  }
}

TEST(FoldChains, WalkAStripWithNoJunctionOnceFromItsLowerTerminal) {
  const Chained c = chain(test::nudged_strip());
  ASSERT_EQ(c.chains.size(), 1u);
  const FoldChain& ch = c.chains[0];
  EXPECT_EQ(c.teddy.reclassified[ch.begin], TriangleClass::Terminal);
  EXPECT_EQ(c.teddy.reclassified[ch.end], TriangleClass::Terminal);
  EXPECT_LT(ch.begin, ch.end);
  EXPECT_EQ(ch.edges.size(), 7u);  // into the first of six sleeves, and out of each
}

TEST(FoldChains, NeverEnterAPrunedTriangle) {
  const Chained c = chain(test::prepared(test::trefoil(), 1.0));
  ASSERT_EQ(c.chains.size(), 3u);  // one junction, three lobes
  const TriangleDual dual = triangle_dual(c.teddy.mesh);
  for (const FoldChain& ch : c.chains) {
    EXPECT_FALSE(c.teddy.pruned[ch.begin]);
    EXPECT_FALSE(c.teddy.pruned[ch.end]);
    // Each edge crossed has kept triangles on both sides.
    for (const auto& [u, v] : ch.edges)
      for (std::uint32_t t = 0; t < c.teddy.mesh.triangles.size(); ++t)
        for (int k = 0; k < 3; ++k)
          if (triangle_edge(c.teddy.mesh, t, k) == std::pair{u, v}) {
            EXPECT_FALSE(c.teddy.pruned[t]);
            EXPECT_NE(kept_neighbour(dual, c.teddy.pruned, t, k), kNone);
          }
  }
}

}  // namespace
}  // namespace orchid

// A column part: a closed body inflated from its outline, which takes no folds.
#include "flower/column_part.h"

#include <gtest/gtest.h>

#include <cmath>
#include <map>

#include "documents.h"
#include "flower/layers.h"

namespace orchid {
namespace {

TEST(ColumnPart, InflatesAColumnIntoAClosedBodyInFrontOfItsLayer) {
  Problems problems;
  auto flower = test::build(R"({"format": "orchid/1", "head": [0, 0], "components": [
    {"id": "c", "kind": "column", "outline": [[-2, 1], [2, 1], [2.5, 5], [0, 8], [-2.5, 5]]}]})", problems);
  ASSERT_TRUE(flower) << format_problem(problems.list().at(0));
  const Part& c = flower->parts[0];
  EXPECT_EQ(c.surface, SurfaceKind::Inflated);
  EXPECT_EQ(c.layer, 3);
  std::map<std::pair<std::uint32_t, std::uint32_t>, int> directed;
  for (const Triangle& t : c.mesh.triangles)
    for (int k = 0; k < 3; ++k) ++directed[{t[k], t[(k + 1) % 3]}];
  for (const auto& [edge, n] : directed) {  // closed: every edge once each way
    EXPECT_EQ(n, 1);
    EXPECT_EQ(directed.count({edge.second, edge.first}), 1u);
  }
  double lo = INFINITY, hi = -INFINITY, ymin = INFINITY;
  for (const Vec3& p : c.mesh.positions) lo = std::min(lo, p.z), hi = std::max(hi, p.z), ymin = std::min(ymin, p.y);
  const double plane = 3 * kLayerGapMetres / 0.001;
  EXPECT_GT(hi - plane, 1.5);           // rounded toward the viewer, about its half-width
  EXPECT_LT(plane - lo, 0.5 * (hi - plane));  // a flatter back
  EXPECT_NEAR(ymin, 0, 1e-9);           // snapped: its base on the head
  Problems fold_problems;
  auto doc = test::read(R"({"format": "orchid/1", "components": [
    {"id": "c", "kind": "column", "outline": [[-2, 1], [2, 1], [2.5, 5], [0, 8], [-2.5, 5]]}],
    "operations": [{"fold": {"component": "c", "at": [0, 4], "angle": 10}}]})", fold_problems);
  ASSERT_TRUE(doc);
  EXPECT_FALSE(build_flower(*doc, fold_problems));
  ASSERT_EQ(fold_problems.size(), 1u);
  EXPECT_NE(fold_problems.list()[0].message.find("cannot be folded"), std::string::npos);
}

}  // namespace
}  // namespace orchid

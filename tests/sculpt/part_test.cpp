// A part's fold sites: its analysis's axes and areas, then its creases', numbered together.
#include "sculpt/part.h"

#include <gtest/gtest.h>

#include "shapes.h"

namespace orchid {
namespace {

Crease crease_across(Vec2 from, Vec2 to) {
  Crease c;
  c.axis.kind = FoldAxis::Kind::Crease;
  c.axis.from = from, c.axis.to = to;
  c.pieces[0].area = 1, c.pieces[1].area = 2;
  return c;
}

TEST(FoldSites, NumberTheCreasesAfterTheAnalysisInTheOrderTheyWereMade) {
  Part part;
  part.analysis = analyze_folds(test::rectangle(20, 4), {-5, 2});
  const std::size_t axes = part.analysis.axes.size(), areas = part.analysis.areas.size();
  ASSERT_GT(axes, 0u);
  part.creases = {crease_across({5, -1}, {5, 5}), crease_across({12, -1}, {12, 5})};
  const FoldSites sites = fold_sites(part);
  ASSERT_EQ(sites.axes.size(), axes + 2);
  ASSERT_EQ(sites.areas.size(), areas + 4);
  for (std::size_t i = 0; i < axes; ++i) EXPECT_EQ(sites.axes[i].kind, part.analysis.axes[i].kind);
  for (std::size_t i = 0; i < areas; ++i) EXPECT_EQ(sites.areas[i].axis, part.analysis.areas[i].axis);
  EXPECT_EQ(sites.axes[axes].from, (Vec2{5, -1}));
  EXPECT_EQ(sites.axes[axes + 1].from, (Vec2{12, -1}));
  for (std::size_t k = 0; k < 4; ++k) EXPECT_EQ(sites.areas[areas + k].axis, static_cast<int>(axes + k / 2));
  EXPECT_EQ(sites.areas[areas + 1].area, 2);  // each crease's pieces in their order
  // The part's own analysis is left as it was.
  EXPECT_EQ(part.analysis.axes.size(), axes);
  EXPECT_EQ(part.analysis.areas.size(), areas);
}

}  // namespace
}  // namespace orchid

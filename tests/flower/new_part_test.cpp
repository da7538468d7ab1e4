// A part's identity and look, from its component.
#include "flower/new_part.h"

#include <gtest/gtest.h>

namespace orchid {
namespace {

TEST(NewPart, TakesTheComponentsIdKindLayerAndTheSurfaceItWillBe) {
  Component c;
  c.id = "dorsal";
  c.kind = ComponentKind::Sepal;
  c.layer = 4;
  const Part part = new_part(c, SurfaceKind::ThreeStroke);
  EXPECT_EQ(part.id, "dorsal");
  EXPECT_EQ(part.kind, ComponentKind::Sepal);
  EXPECT_EQ(part.layer, 4);
  EXPECT_EQ(part.surface, SurfaceKind::ThreeStroke);
  EXPECT_TRUE(part.mesh.positions.empty());
}

TEST(NewPart, ColoursAComponentWithNoColourByItsKindAndKeepsAGivenOne) {
  Component c;
  c.kind = ComponentKind::Labellum;
  const Color lip = new_part(c, SurfaceKind::Profile).material.color;
  EXPECT_EQ(lip.r, default_color(ComponentKind::Labellum).r);
  EXPECT_EQ(lip.g, default_color(ComponentKind::Labellum).g);
  EXPECT_NE(default_color(ComponentKind::Labellum).g, default_color(ComponentKind::Petal).g);
  c.material.color = {0.1, 0.2, 0.3};
  c.material.color_given = true;
  const Color given = new_part(c, SurfaceKind::Profile).material.color;
  EXPECT_EQ(given.r, 0.1);
  EXPECT_EQ(given.g, 0.2);
  EXPECT_EQ(given.b, 0.3);
}

}  // namespace
}  // namespace orchid

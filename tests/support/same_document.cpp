// Documents compared field by field, with the component or operation named on failure.
#include "same_document.h"

#include <gtest/gtest.h>

#include <string>
#include <variant>

namespace orchid::test {
namespace {

void expect_same_stroke(const Stroke& a, const Stroke& b, const std::string& what) {
  EXPECT_EQ(a.points, b.points) << what;
}

void expect_same_component(const Component& a, const Component& b) {
  const std::string& id = a.id;
  EXPECT_EQ(a.id, b.id);
  EXPECT_EQ(a.kind, b.kind) << id;
  EXPECT_EQ(a.surface, b.surface) << id;
  expect_same_stroke(a.outline, b.outline, id + " outline");
  expect_same_stroke(a.axis, b.axis, id + " axis");
  expect_same_stroke(a.left, b.left, id + " left");
  expect_same_stroke(a.right, b.right, id + " right");
  expect_same_stroke(a.profile, b.profile, id + " profile");
  ASSERT_EQ(a.modifiers.size(), b.modifiers.size()) << id;
  for (std::size_t i = 0; i < a.modifiers.size(); ++i) {
    EXPECT_EQ(a.modifiers[i].kind, b.modifiers[i].kind) << id;
    EXPECT_EQ(a.modifiers[i].at, b.modifiers[i].at) << id;
    EXPECT_EQ(a.modifiers[i].curve, b.modifiers[i].curve) << id;
  }
  EXPECT_EQ(a.ripple_height, b.ripple_height) << id;
  EXPECT_EQ(a.ripple_count, b.ripple_count) << id;
  EXPECT_EQ(a.depth, b.depth) << id;
  EXPECT_EQ(a.detail, b.detail) << id;
  EXPECT_EQ(a.layer, b.layer) << id;
  EXPECT_EQ(a.snap, b.snap) << id;
  EXPECT_EQ(a.material.color_given, b.material.color_given) << id;
  EXPECT_EQ(a.material.color.r, b.material.color.r) << id;
  EXPECT_EQ(a.material.color.g, b.material.color.g) << id;
  EXPECT_EQ(a.material.color.b, b.material.color.b) << id;
}

void expect_same_action(const Operation& a, const Operation& b) {
  ASSERT_EQ(a.action.index(), b.action.index());
  if (auto* f = std::get_if<FoldOp>(&a.action)) {
    const FoldOp& g = std::get<FoldOp>(b.action);
    EXPECT_EQ(f->at, g.at);
    EXPECT_EQ(f->angle, g.angle);
    EXPECT_EQ(f->drag.has_value(), g.drag.has_value());
    if (f->drag && g.drag) {
      EXPECT_EQ(*f->drag, *g.drag);
    }
    EXPECT_EQ(f->arc, g.arc);
    EXPECT_EQ(f->rigidity, g.rigidity);
    EXPECT_EQ(f->law, g.law);
  } else if (auto* c = std::get_if<CreaseOp>(&a.action)) {
    const CreaseOp& d = std::get<CreaseOp>(b.action);
    EXPECT_EQ(c->line, d.line);
    EXPECT_EQ(c->side, d.side);
    EXPECT_EQ(c->angle, d.angle);
  } else if (auto* r = std::get_if<RotateOp>(&a.action)) {
    const RotateOp& s = std::get<RotateOp>(b.action);
    EXPECT_EQ(r->yaw, s.yaw);
    EXPECT_EQ(r->pitch, s.pitch);
    ASSERT_EQ(r->trackball.has_value(), s.trackball.has_value());
    if (r->trackball) {
      EXPECT_TRUE((*r->trackball)[0] == (*s.trackball)[0] && (*r->trackball)[1] == (*s.trackball)[1]);
    }
  } else if (auto* m = std::get_if<MirrorOp>(&a.action)) {
    EXPECT_EQ(m->as, std::get<MirrorOp>(b.action).as);
  } else {
    const ArrangeOp& x = std::get<ArrangeOp>(a.action);
    const ArrangeOp& y = std::get<ArrangeOp>(b.action);
    EXPECT_EQ(x.petal, y.petal);
    EXPECT_EQ(x.sepal_angle, y.sepal_angle);
    EXPECT_EQ(x.petal_angle, y.petal_angle);
  }
}

}  // namespace

void expect_same_document(const Document& a, const Document& b) {
  EXPECT_EQ(a.name, b.name);
  EXPECT_EQ(a.units, b.units);
  EXPECT_EQ(a.head, b.head);
  ASSERT_EQ(a.components.size(), b.components.size());
  for (std::size_t i = 0; i < a.components.size(); ++i) expect_same_component(a.components[i], b.components[i]);
  ASSERT_EQ(a.operations.size(), b.operations.size());
  for (std::size_t i = 0; i < a.operations.size(); ++i) {
    EXPECT_EQ(a.operations[i].component, b.operations[i].component) << "operation " << i;
    expect_same_action(a.operations[i], b.operations[i]);
  }
}

}  // namespace orchid::test

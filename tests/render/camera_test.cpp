#include "render/camera.h"

#include <gtest/gtest.h>

#include <cmath>

#include "document/read_document.h"

namespace orchid {
namespace {

Flower flower() {
  Problems problems;
  auto doc = read_document(SourceFile("f.json", R"({"format": "orchid/1", "components": [
      {"id": "a", "kind": "petal", "outline": [[-30, -5], [10, -5], [10, 25], [-30, 25]]}]})"),
                           problems);
  Flower f = *build_flower(*doc, problems);
  for (Vec3& p : f.parts[0].mesh.positions) p.z += 0.3 * p.x;  // not flat, so every view sees depth
  return f;
}

// Where p lands in the image, in units of the half-width and half-height.
std::pair<double, double> project(const Camera& c, Vec3 p, double aspect) {
  const Vec3 forward = normalized(c.look_at - c.location);
  const Vec3 right = normalized(cross(forward, c.sky));
  const Vec3 up = cross(right, forward);
  const Vec3 d = p - c.location;
  const double depth = dot(d, forward);
  const double tan_h = std::tan(c.horizontal_angle_degrees * M_PI / 360);
  return {dot(d, right) / depth / tan_h, dot(d, up) / depth / (tan_h / aspect)};
}

class FrameFlower : public ::testing::TestWithParam<View> {};

TEST_P(FrameFlower, PutsEveryVertexInFrameAndFillsIt) {
  const Flower f = flower();
  for (double aspect : {4.0 / 3.0, 1.0, 0.5}) {
    const Camera c = frame_flower(f, GetParam(), aspect);
    double widest = 0;
    for (const Vec3& q : f.parts[0].mesh.positions) {
      auto [x, y] = project(c, q * 0.001, aspect);
      ASSERT_LE(std::fabs(x), 1.0) << view_name(GetParam()) << " aspect " << aspect;
      ASSERT_LE(std::fabs(y), 1.0) << view_name(GetParam()) << " aspect " << aspect;
      widest = std::max({widest, std::fabs(x), std::fabs(y)});
    }
    EXPECT_GT(widest, 0.8) << "the flower should fill most of the frame";
  }
}

INSTANTIATE_TEST_SUITE_P(Views, FrameFlower, ::testing::Values(View::Front, View::ThreeQuarter, View::Side, View::Top),
                         [](const auto& v) {
                           std::string n = view_name(v.param);
                           for (char& ch : n) if (ch == '-') ch = '_';
                           return n;
                         });

TEST(FrameFlowerFront, LooksAlongMinusZAtTheCentre) {
  const Camera c = frame_flower(flower(), View::Front, 4.0 / 3.0);
  EXPECT_NEAR(c.location.x, c.look_at.x, 1e-12);
  EXPECT_NEAR(c.location.y, c.look_at.y, 1e-12);
  EXPECT_GT(c.location.z, c.look_at.z);
  EXPECT_NEAR(c.look_at.x, -0.010, 1e-9);  // the centre of x from -30 to 10 mm
}

TEST(ParseView, KnowsTheFourViews) {
  EXPECT_EQ(parse_view("three-quarter"), View::ThreeQuarter);
  for (View v : {View::Front, View::ThreeQuarter, View::Side, View::Top}) EXPECT_EQ(parse_view(view_name(v)), v);
  EXPECT_EQ(parse_view("isometric"), std::nullopt);
}

}  // namespace
}  // namespace orchid

// Onion-skin layers: each part on its own plane, in layer order.
#include "flower/layers.h"

#include <gtest/gtest.h>

#include <cmath>

#include "documents.h"

namespace orchid {
namespace {

TEST(Layers, LayEachLayerInFrontOfTheOneBehind) {
  Problems problems;
  auto flower = test::build(R"({"format": "orchid/1", "head": [0, 0], "components": [
    {"id": "back", "kind": "sepal", "outline": [[5, -3], [25, -3], [25, 3], [5, 3]], "detail": 1},
    {"id": "front", "kind": "petal", "snap": false, "outline": [[5, -3], [25, -3], [25, 3], [5, 3]], "detail": 1}]})",
                            problems);
  ASSERT_TRUE(flower);
  const double z_back = flower->parts[0].mesh.positions[0].z, z_front = flower->parts[1].mesh.positions[0].z;
  EXPECT_LT(z_back, z_front);
  EXPECT_NEAR((z_front - z_back) * metres_per_unit(flower->units), kLayerGapMetres, 1e-12);
}

TEST(Layers, PutTwoPartsOfOneLayerOnDifferentPlanesWithinTheLayersGap) {
  PartNames names;
  names.parts = {{"a", Origin{"a", nullptr, 1}}, {"b", Origin{"b", nullptr, 0}}, {"c", Origin{"c", nullptr, 1}}};
  const std::vector<double> z = plane_heights(names, 0.001);  // millimetres: the gap is 0.2
  ASSERT_EQ(z.size(), 3u);
  EXPECT_DOUBLE_EQ(z[0], 0.2);   // the first of layer 1 on the layer's plane
  EXPECT_DOUBLE_EQ(z[1], 0.0);   // alone on layer 0
  EXPECT_DOUBLE_EQ(z[2], 0.3);   // the second of layer 1 halfway to layer 2
  EXPECT_DOUBLE_EQ(plane_heights(names, 0.01)[2], 0.03);  // the same gap in centimetres
}

TEST(Layers, GiveEveryPartItsOwnPlaneInLayerOrder) {
  // Onion skin with no z-fighting: sepals behind petals behind the labellum, and within
  // a layer (the copies too) each part a fraction of the gap in front of the last.
  Problems problems;
  auto f = test::with_ops(test::kParts, R"({"arrange": {"sepal": "s", "petal": "p"}})", problems);
  ASSERT_TRUE(f);
  std::vector<std::pair<int, double>> planes;  // layer, the plane of a flat part
  for (const Part& part : f->parts) {
    if (part.surface != SurfaceKind::Cutout) continue;
    const double z = part.mesh.positions[0].z;
    for (const Vec3& p : part.mesh.positions) EXPECT_EQ(p.z, z);
    planes.push_back({part.layer, z});
  }
  ASSERT_EQ(planes.size(), 5u);
  const double gap = kLayerGapMetres / metres_per_unit(f->units);
  for (std::size_t i = 0; i < planes.size(); ++i)
    for (std::size_t j = 0; j < planes.size(); ++j) {
      if (i == j) continue;
      EXPECT_GE(std::fabs(planes[i].second - planes[j].second), gap / 4 - 1e-12);
      if (planes[i].first < planes[j].first) {
        EXPECT_LT(planes[i].second, planes[j].second);
      }
    }
}

}  // namespace
}  // namespace orchid

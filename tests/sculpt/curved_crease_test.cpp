// Curved creases: the lifted piece turns about blended hinge lines, the sheet continuous,
// the crease and the other side still.
#include "sculpt/curved_crease.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <string>

#include "documents.h"
#include "flower/layers.h"
#include "geometry/polyline.h"
#include "sculpt/fold.h"
#include "sculpt/fold_stretch.h"

namespace orchid {
namespace {

double distance_to_polyline(Vec2 p, const std::vector<Vec2>& line) {
  double d = INFINITY;
  for (std::size_t k = 0; k + 1 < line.size(); ++k) d = std::min(d, distance_to_segment(p, line[k], line[k + 1]));
  return d;
}

// An arc of `n` + 1 points about `centre`, from `from` to `to` degrees.
std::vector<Vec2> arc(Vec2 centre, double r, double from, double to, int n) {
  std::vector<Vec2> points;
  for (int k = 0; k <= n; ++k) {
    const double a = (from + (to - from) * k / n) * M_PI / 180;
    points.push_back({centre.x + r * std::cos(a), centre.y + r * std::sin(a)});
  }
  return points;
}

std::string json_points(const std::vector<Vec2>& points) {
  std::string out = "[";
  char b[64];
  for (std::size_t i = 0; i < points.size(); ++i) {
    std::snprintf(b, sizeof b, "%s[%.17g, %.17g]", i ? ", " : "", points[i].x, points[i].y);
    out += b;
  }
  return out + "]";
}

// A 20 x 20 square "q" (unsnapped) with the one crease `line`, lifting `side` by `angle`.
std::optional<Flower> creased_square(const std::vector<Vec2>& line, Vec2 side, double angle, Problems& problems) {
  char tail[128];
  std::snprintf(tail, sizeof tail, R"(, "side": [%.17g, %.17g], "angle": %.17g}}]})", side.x, side.y, angle);
  return test::build(R"({"format": "orchid/1", "components": [{"id": "q", "kind": "cutout", "detail": 0.7,
    "snap": false, "outline": [[0,0],[20,0],[20,20],[0,20]]}], "operations": [{"crease": {"component": "q",
    "line": )" + json_points(line) + tail,
                     problems);
}

// A square grid of `cells` x `cells` over [lo, lo + size], as a flat mesh.
FlatMesh grid(Vec2 lo, double size, int cells) {
  FlatMesh m;
  for (int j = 0; j <= cells; ++j)
    for (int i = 0; i <= cells; ++i) m.vertices.push_back({lo.x + size * i / cells, lo.y + size * j / cells});
  auto at = [&](int i, int j) { return static_cast<std::uint32_t>(j * (cells + 1) + i); };
  for (int j = 0; j < cells; ++j)
    for (int i = 0; i < cells; ++i) {
      m.triangles.push_back({at(i, j), at(i + 1, j), at(i + 1, j + 1)});
      m.triangles.push_back({at(i, j), at(i + 1, j + 1), at(i, j + 1)});
    }
  return m;
}

TEST(HingeFrame, OfAStraightOrCollinearHingeIsTheLinesOwn) {
  const std::vector<Vec2> straight{{0, 0}, {10, 0}}, collinear{{0, 0}, {2, 0}, {7, 0}, {10, 0}};
  for (Vec2 p : {Vec2{3, 4}, Vec2{-5, 2}, Vec2{15, 0.5}, Vec2{5, 40}}) {
    for (const auto* hinge : {&straight, &collinear}) {
      const HingeFrame f = hinge_frame(*hinge, p);
      EXPECT_NEAR(f.normal.x, 0, 1e-12);
      EXPECT_NEAR(f.normal.y, 1, 1e-12);  // the lifted side is on the hinge's left
      EXPECT_NEAR(f.distance, p.y, 1e-12 * (1 + p.y));
    }
  }
}

TEST(HingeFrame, PutsPointsOnTheHingeOnItAtDistanceZero) {
  const std::vector<Vec2> bent{{0, 0}, {5, 2}, {10, 0}};
  for (Vec2 p : {Vec2{5, 2}, Vec2{2.5, 1}, Vec2{7.5, 1}, Vec2{0, 0}}) EXPECT_EQ(hinge_frame(bent, p).distance, 0);
  // And toward it the distance shrinks with the gap: continuous onto the crease.
  for (double gap : {1e-3, 1e-6, 1e-9}) {
    const HingeFrame f = hinge_frame(bent, Vec2{2.5, 1} + Vec2{-2, 5} * (gap / std::sqrt(29.0)));
    EXPECT_NEAR(f.distance, gap, gap * 1e-3) << gap;
  }
}

TEST(ApplyCurvedCrease, OnAStraightHingeIsTheRigidFoldAboutIt) {
  const FlatMesh m = grid({-3, 0.5}, 8, 8);
  std::vector<char> moving(m.vertices.size(), 1);
  std::vector<Vec3> curved, rigid;
  for (Vec2 p : m.vertices) curved.push_back({p.x, p.y, 0.4});
  rigid = curved;
  apply_curved_crease({{-5, 0}, {1, 0}, {9, 0}}, 0.7, 0.4, m.vertices, moving, curved);
  FoldSpec spec;
  spec.origin = {-5, 0}, spec.direction = {1, 0}, spec.normal = {0, 1};
  spec.plane_z = 0.4, spec.angle = 0.7, spec.rigidity = 1;
  apply_fold(spec, m.vertices, moving, rigid);
  for (std::size_t i = 0; i < curved.size(); ++i) EXPECT_NEAR(length(curved[i] - rigid[i]), 0, 1e-12);
}

TEST(ApplyCurvedCrease, LeavesPointsOnTheCreaseWhereTheyAre) {
  const std::vector<Vec2> bent{{0, 0}, {5, 2}, {10, 0}};
  const std::vector<Vec2> on{{5, 2}, {2.5, 1}, {7.5, 1}, {1, 0.4}};
  std::vector<Vec3> positions;
  for (Vec2 p : on) positions.push_back({p.x, p.y, 0.2});
  const std::vector<Vec3> before = positions;
  apply_curved_crease(bent, 1.2, 0.2, on, std::vector<char>(on.size(), 1), positions);
  EXPECT_EQ(positions, before);
}

TEST(CurvedCrease, NestsWithFoldsWhateverTheOrder) {
  // A bent crease across the middle lobe, the lobe beyond it folded and the whole right
  // side: the crease's piece is carried from where it hangs on its curve.
  const std::string parent = R"({"fold": {"component": "t", "at": [9, 0.5], "angle": 60, "law": "isometric"}})";
  const std::string child = R"({"fold": {"component": "t", "at": [20, 0], "angle": 60, "law": "isometric"}})";
  const std::string crease =
      R"({"crease": {"component": "t", "line": [[8, -6], [9, -2], [10, 0], [9, 2], [8, 6]], "side": [12, 0], "angle": 40}})";
  const std::string straight =
      R"({"crease": {"component": "t", "line": [[9, -6], [9, 6]], "side": [12, 0], "angle": 40}})";
  Problems p1, p2, p3, p4;
  auto a = test::with_ops(test::kLobes, parent + "," + child + "," + crease, p1);
  auto b = test::with_ops(test::kLobes, crease + "," + child + "," + parent, p2);
  auto c = test::with_ops(test::kLobes, parent + "," + child + "," + straight, p3);
  auto d = test::with_ops(test::kLobes, crease, p4);
  ASSERT_TRUE(a && b && c && d);
  ASSERT_TRUE(is_curved(a->parts[0].creases.at(0)));
  // No tear: the sheet stretches about as much as the folds with a straight crease there
  // and the curved crease alone do (a curved crease stretches the lifted piece by design).
  const double alone = std::max(worst_stretch(c->parts[0].flat, c->parts[0].mesh.positions),
                                worst_stretch(d->parts[0].flat, d->parts[0].mesh.positions));
  EXPECT_LT(worst_stretch(a->parts[0].flat, a->parts[0].mesh.positions), alone + 0.05);
  for (std::size_t i = 0; i < a->parts[0].mesh.positions.size(); ++i)
    ASSERT_NEAR(length(a->parts[0].mesh.positions[i] - b->parts[0].mesh.positions[i]), 0, 1e-9);
}

// The worst stretch of a grid over the lifted side of `hinge`, folded by `angle`.
double grid_stretch(const std::vector<Vec2>& hinge, Vec2 lo, double size, int cells, double angle) {
  const FlatMesh m = grid(lo, size, cells);
  std::vector<Vec3> flat;
  for (Vec2 p : m.vertices) flat.push_back({p.x, p.y, 0});
  return curved_crease_stretch(hinge, angle, 0, m, std::vector<char>(m.vertices.size(), 1), flat);
}

TEST(ApplyCurvedCrease, KeepsTheSheetContinuousWhereVerticesSeeDifferentSegments) {
  // A coarse bend (30 degrees) with the lifted side in its concave corner, where two
  // segments' own turns would tear the sheet apart along the bisector: blended, the
  // worst stretch stays the same as the grid grows 4 times finer (a tear would make it
  // 4 times larger), and it is bounded.
  const std::vector<Vec2> bent{{-10, 0}, {0, 0}, {10 * std::cos(M_PI / 6), 10 * std::sin(M_PI / 6)}};
  const double coarse = grid_stretch(bent, {-4, 1}, 6, 24, M_PI / 2);
  const double fine = grid_stretch(bent, {-4, 1}, 6, 96, M_PI / 2);
  EXPECT_LT(fine, 1.3 * coarse);
  EXPECT_LT(fine, 0.6);
  // A smooth arc (radius 20, 64 segments) bends the sheet far less.
  const std::vector<Vec2> round = arc({0, -20}, 20, 160, 20, 64);
  EXPECT_LT(grid_stretch(round, {-4, 0.5}, 6, 96, M_PI / 2), 0.35);
  std::printf("grid stretch at 90 degrees: bend %.4f (fine %.4f), arc %.4f\n", coarse, fine,
              grid_stretch(round, {-4, 0.5}, 6, 96, M_PI / 2));
}

TEST(CurvedCrease, ACollinearPolylineFoldsAsTheStraightCrease) {
  Problems p1, p2;
  auto straight = creased_square({{-5, 8}, {25, 8}}, {10, 15}, 60, p1);
  auto polyline = creased_square({{-5, 8}, {3, 8}, {9.5, 8}, {17, 8}, {25, 8}}, {10, 15}, 60, p2);
  ASSERT_TRUE(straight && polyline);
  const Part &a = straight->parts[0], &b = polyline->parts[0];
  ASSERT_EQ(a.creases.size(), 1u);
  EXPECT_FALSE(is_curved(a.creases[0]));
  EXPECT_TRUE(is_curved(b.creases[0]));  // so the curved construction is what is compared
  ASSERT_EQ(a.mesh.positions.size(), b.mesh.positions.size());
  for (std::size_t i = 0; i < a.mesh.positions.size(); ++i)
    EXPECT_NEAR(length(a.mesh.positions[i] - b.mesh.positions[i]), 0, 1e-9) << i;
  EXPECT_NEAR(a.folds[0].stretch_linear, b.folds[0].stretch_linear, 1e-9);
}

// A square creased along an arc, its lifted side on the arc's convex or concave side.
void expect_paper_like(Vec2 side, double angle) {
  Problems problems;
  const std::vector<Vec2> line = arc({10, -12}, 24, 150, 30, 48);  // top at y = 12
  auto flower = creased_square(line, side, angle, problems);
  ASSERT_TRUE(flower) << format_problem(problems.list().at(0));
  const Part& part = flower->parts[0];
  const std::vector<Vec2> hinge = crease_hinge(part.creases.at(0));
  const double plane = kLayerGapMetres / 0.001 * default_layer(ComponentKind::Cutout);
  const bool beyond = side.y > 12;  // the lifted side: outside the arc's circle
  const Vec2 centre{10, -12};
  std::size_t lifted = 0;
  for (std::size_t i = 0; i < part.flat.vertices.size(); ++i) {
    const Vec2 p = part.flat.vertices[i];
    const Vec3 q = part.mesh.positions[i];
    const double d = distance_to_polyline(p, hinge);
    const bool on_lifted_side = (distance(p, centre) > 24) == beyond;
    if (!on_lifted_side && d > 1e-9) {
      EXPECT_EQ(q, (Vec3{p.x, p.y, plane})) << "the other side keeps its place";
    } else if (on_lifted_side && d > 1e-9) {
      ++lifted;
      EXPECT_GT((q.z - plane) * angle, 0) << "toward the angle's side";
      // It moves no more than a rigid turn about the crease at its distance would
      // (with room for the blend): near the crease it stays put.
      EXPECT_LT(distance(Vec2{q.x, q.y}, p) + std::fabs(q.z - plane), 2.4 * d + 1e-9);
    }
  }
  EXPECT_GT(lifted, 50u);
  ASSERT_EQ(part.folds.size(), 1u);
  EXPECT_LT(part.folds[0].stretch_linear, 0.25);
  EXPECT_EQ(part.folds[0].stretch_linear, part.folds[0].stretch_isometric);  // a hinge under both laws
  std::printf("square, arc crease, side (%g, %g), %g degrees: worst stretch %.4f\n", side.x, side.y, angle,
              part.folds[0].stretch_linear);
}

TEST(CurvedCrease, LiftsTheConvexSideLeavingTheCreaseAndTheOtherSideStill) { expect_paper_like({10, 17}, 60); }
TEST(CurvedCrease, LiftsTheConcaveSideLeavingTheCreaseAndTheOtherSideStill) { expect_paper_like({10, 4}, -60); }

}  // namespace
}  // namespace orchid

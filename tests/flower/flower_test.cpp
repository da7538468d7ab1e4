#include "flower/flower.h"

#include <gtest/gtest.h>

#include <map>

#include "document/read_document.h"
#include "flower/layers.h"
#include "mesh_checks.h"

namespace orchid {
namespace {

std::optional<Flower> build(const std::string& text, Problems& problems) {
  auto doc = read_document(SourceFile("f.json", text), problems);
  if (!doc) return std::nullopt;
  return build_flower(*doc, problems);
}

const char* kTwoParts = R"({"format": "orchid/1", "head": [0, 0], "components": [
  {"id": "back", "kind": "sepal", "outline": [[5, -3], [25, -3], [25, 3], [5, 3]], "detail": 1},
  {"id": "front", "kind": "petal", "snap": false, "outline": [[5, -3], [25, -3], [25, 3], [5, 3]], "detail": 1}]})";

TEST(BuildFlower, SnapsPartsToTheHeadUnlessToldNot) {
  Problems problems;
  auto flower = build(kTwoParts, problems);
  ASSERT_TRUE(flower);
  double back_min_x = INFINITY, front_min_x = INFINITY;
  for (const Vec3& p : flower->parts[0].mesh.positions) back_min_x = std::min(back_min_x, p.x);
  for (const Vec3& p : flower->parts[1].mesh.positions) front_min_x = std::min(front_min_x, p.x);
  EXPECT_NEAR(back_min_x, 0, 1e-12);   // the edge nearest the head now touches it
  EXPECT_NEAR(front_min_x, 5, 1e-12);  // snap: false
}

TEST(BuildFlower, LaysEachLayerInFrontOfTheOneBehind) {
  Problems problems;
  auto flower = build(kTwoParts, problems);
  ASSERT_TRUE(flower);
  const double z_back = flower->parts[0].mesh.positions[0].z, z_front = flower->parts[1].mesh.positions[0].z;
  EXPECT_LT(z_back, z_front);
  EXPECT_NEAR((z_front - z_back) * metres_per_unit(flower->units), kLayerGapMetres, 1e-12);
}

TEST(BuildFlower, GivesEveryVertexAUnitNormalTowardTheViewerAndAUvInTheUnitSquare) {
  Problems problems;
  auto flower = build(kTwoParts, problems);
  ASSERT_TRUE(flower);
  const Mesh3& m = flower->parts[0].mesh;
  ASSERT_EQ(m.normals.size(), m.positions.size());
  ASSERT_EQ(m.uvs.size(), m.positions.size());
  for (std::size_t i = 0; i < m.positions.size(); ++i) {
    EXPECT_EQ(m.normals[i], (Vec3{0, 0, 1}));
    EXPECT_GE(m.uvs[i].x, 0);
    EXPECT_LE(m.uvs[i].x, 1);
    EXPECT_GE(m.uvs[i].y, 0);
    EXPECT_LE(m.uvs[i].y, 1);
  }
  EXPECT_TRUE(test::is_manifold_disk(flower->parts[0].flat));
}

TEST(BuildFlower, InflatesAColumnIntoAClosedBodyInFrontOfItsLayer) {
  Problems problems;
  auto flower = build(R"({"format": "orchid/1", "head": [0, 0], "components": [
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
  auto doc = read_document(SourceFile("f.json", R"({"format": "orchid/1", "components": [
    {"id": "c", "kind": "column", "outline": [[-2, 1], [2, 1], [2.5, 5], [0, 8], [-2.5, 5]]}],
    "operations": [{"fold": {"component": "c", "at": [0, 4], "angle": 10}}]})"), fold_problems);
  ASSERT_TRUE(doc);
  EXPECT_FALSE(build_flower(*doc, fold_problems));
  ASSERT_EQ(fold_problems.size(), 1u);
  EXPECT_NE(fold_problems.list()[0].message.find("cannot be folded"), std::string::npos);
}

TEST(BuildFlower, PlacesASelfCrossingOutlineAtTheOffendingPoint) {
  Problems problems;
  EXPECT_FALSE(build(R"({"format": "orchid/1", "components": [
    {"id": "bow", "kind": "cutout",
     "outline": [[0, 0], [4, 4], [4, 0], [0, 4]]}]})",
                     problems));
  ASSERT_EQ(problems.size(), 1u);
  const Problem& p = problems.list()[0];
  EXPECT_EQ(p.component, "bow");
  EXPECT_EQ(p.line, 3u);
  EXPECT_EQ(p.column, 18u);  // point 0
  EXPECT_NE(p.message.find("crosses itself at (2, 2)"), std::string::npos) << p.message;
}

TEST(BuildFlower, RefusesADetailThatWouldMakeAnAbsurdMesh) {
  Problems problems;
  EXPECT_FALSE(build(R"({"format": "orchid/1", "components": [
    {"id": "huge", "kind": "cutout", "detail": 1e-6, "outline": [[0, 0], [40, 0], [40, 40]]}]})",
                     problems));
  ASSERT_EQ(problems.size(), 1u);
  EXPECT_NE(problems.list()[0].message.find("more than the limit"), std::string::npos);
}

TEST(BuildFlower, RefusesAnOutlineTooSmallForGltfFloats) {
  Problems tiny, far;
  EXPECT_FALSE(build(R"({"format": "orchid/1", "components": [
    {"id": "dust", "kind": "cutout", "outline": [[0, 0], [1e-6, 0], [0, 1e-6]]}]})",
                     tiny));
  ASSERT_EQ(tiny.size(), 1u);
  EXPECT_NE(tiny.list()[0].message.find("smaller than a micrometre"), std::string::npos);
  EXPECT_FALSE(build(R"({"format": "orchid/1", "head": [900000, 0], "components": [
    {"id": "speck", "kind": "cutout", "outline": [[0, 0], [0.01, 0], [0, 0.01]]}]})",
                     far));
  ASSERT_EQ(far.size(), 1u);
  EXPECT_NE(far.list()[0].message.find("too small to keep its shape"), std::string::npos);
}

TEST(BuildFlower, RefusesAZeroAreaOutline) {
  Problems problems;
  EXPECT_FALSE(build(R"({"format": "orchid/1", "components": [
    {"id": "flat", "kind": "cutout", "outline": [[0, 0], [1, 1], [2, 2]]}]})",
                     problems));
  ASSERT_EQ(problems.size(), 1u);
  EXPECT_NE(problems.list()[0].message.find("no area"), std::string::npos);
}

}  // namespace
}  // namespace orchid

namespace orchid {
namespace {

// A body, a neck, a lobe, a narrower neck and a small lobe: two nested foldable areas.
const char* kLobes = R"({"format": "orchid/1", "components": [
  {"id": "t", "kind": "cutout", "detail": 0.8, "snap": false,
   "outline": [[-20,-10],[0,-10],[0,-1.5],[4,-1.5],[4,-4],[14,-4],[14,-1],[18,-1],[18,-2.5],[23,-2.5],
               [23,2.5],[18,2.5],[18,1],[14,1],[14,4],[4,4],[4,1.5],[0,1.5],[0,10],[-20,10]]}],
 "operations": [)";

std::optional<Flower> with_ops(const std::string& ops, Problems& problems) {
  return build(std::string(kLobes) + ops + "]}", problems);
}

Problem only(const std::string& ops) {
  Problems problems;
  EXPECT_FALSE(with_ops(ops, problems).has_value());
  EXPECT_EQ(problems.size(), 1u);
  for (const Problem& p : problems.list()) std::cerr << format_problem(p) << "\n";
  return problems.empty() ? Problem{} : problems.list()[0];
}

TEST(Operations, RefuseAnUnknownComponentAtItsPlace) {
  const Problem p = only(R"({"fold": {"component": "x", "at": [15, 0], "angle": 30}})");
  EXPECT_NE(p.message.find("no component 'x'"), std::string::npos);
  EXPECT_EQ(p.line, 5u);
}

TEST(Operations, RefuseAnAtOutsideTheOutline) {
  EXPECT_NE(only(R"({"fold": {"component": "t", "at": [50, 0], "angle": 30}})").message.find("outside the outline"),
            std::string::npos);
}

TEST(Operations, RefuseACreaseThatDoesNotCutThePartInTwo) {
  EXPECT_NE(only(R"({"crease": {"component": "t", "line": [[16, -0.5], [16, 0.5]], "side": [20, 0], "angle": 30}})")
                .message.find("does not cut the outline in two"),
            std::string::npos);
  EXPECT_NE(only(R"({"crease": {"component": "t", "line": [[16, -9], [16, 9]], "side": [40, 0], "angle": 30}})")
                .message.find("outside the outline"),
            std::string::npos);
}

TEST(Operations, RefuseAnAngleThatIsNotAFiniteNumberOrADragAway) {
  Problems problems;
  EXPECT_FALSE(read_document(SourceFile("f.json", std::string(kLobes) + R"({"fold": {"component": "t", "at": [15, 0], "angle": "x"}}]})"), problems));
  EXPECT_NE(problems.list().at(0).message.find("must be a number"), std::string::npos);
  EXPECT_NE(only(R"({"fold": {"component": "t", "at": [20, 0], "drag": [5, 0]}})").message.find("drag toward"),
            std::string::npos);
}

TEST(Operations, FoldTheSmallestAreaUnderThePointAndLeaveTheRestFlat) {
  Problems problems;
  auto flower = with_ops(R"({"fold": {"component": "t", "at": [20, 0], "angle": 60}})", problems);
  ASSERT_TRUE(flower) << format_problem(problems.list().at(0));
  const Part& part = flower->parts[0];
  ASSERT_EQ(part.folds.size(), 1u);
  const double plane = kLayerGapMetres / 0.001 * default_layer(ComponentKind::Cutout);
  double lifted = 0;
  for (std::size_t i = 0; i < part.flat.vertices.size(); ++i) {
    const Vec2 p = part.flat.vertices[i];
    if (p.x < 13.9) {
      EXPECT_EQ(part.mesh.positions[i], (Vec3{p.x, p.y, plane}));  // the fixed side never moves
    }
    if (p.x > 15) lifted = std::max(lifted, part.mesh.positions[i].z - plane);
  }
  EXPECT_GT(lifted, 3);  // the small lobe lifts toward the viewer
  EXPECT_GT(part.folds[0].stretch_linear, part.folds[0].stretch_isometric);
}

TEST(Operations, FoldChildrenBeforeParentsWhateverTheirOrder) {
  Problems p1, p2;
  const std::string parent = R"({"fold": {"component": "t", "at": [9, 0], "angle": 30}})";
  const std::string child = R"({"fold": {"component": "t", "at": [20, 0], "angle": 45}})";
  auto a = with_ops(parent + "," + child, p1), b = with_ops(child + "," + parent, p2);
  ASSERT_TRUE(a && b);
  const Part& part = a->parts[0];
  ASSERT_EQ(part.folds.size(), 2u);
  EXPECT_EQ(fold_sites(part).areas[static_cast<std::size_t>(part.folds[0].area)].parent, part.folds[1].area);  // child first
  for (std::size_t i = 0; i < a->parts[0].mesh.positions.size(); ++i)
    EXPECT_NEAR(length(a->parts[0].mesh.positions[i] - b->parts[0].mesh.positions[i]), 0, 1e-12);
}

double worst_final_stretch(const Part& part) {
  double worst = 0;
  for (const Triangle& t : part.flat.triangles)
    for (int k = 0; k < 3; ++k) {
      const auto a = t[k], b = t[(k + 1) % 3];
      worst = std::max(worst, std::fabs(length(part.mesh.positions[b] - part.mesh.positions[a]) /
                                            distance(part.flat.vertices[a], part.flat.vertices[b]) - 1));
    }
  return worst;
}

TEST(Operations, NestCreasesWithFoldsWhateverTheOrder) {
  // A crease across the middle lobe, a fold of the lobe beyond it and of the whole right
  // side: however they are listed, the child folds first and its holder carries it.
  const std::string parent = R"({"fold": {"component": "t", "at": [9, 0.5], "angle": 90, "law": "isometric"}})";
  const std::string child = R"({"fold": {"component": "t", "at": [20, 0], "angle": 90, "law": "isometric"}})";
  const std::string crease = R"({"crease": {"component": "t", "line": [[9, -6], [9, 6]], "side": [12, 0], "angle": 40}})";
  Problems p1, p2;
  auto a = with_ops(parent + "," + child + "," + crease, p1), b = with_ops(crease + "," + child + "," + parent, p2);
  ASSERT_TRUE(a && b);
  EXPECT_LT(worst_final_stretch(a->parts[0]), 0.1);  // no tear; what is left is the hinge's row of triangles
  for (std::size_t i = 0; i < a->parts[0].mesh.positions.size(); ++i)
    ASSERT_NEAR(length(a->parts[0].mesh.positions[i] - b->parts[0].mesh.positions[i]), 0, 1e-9);
}

TEST(Operations, FoldAnAreaTheRightWayWhenAtLiesOnItsAxis) {
  Problems problems;
  auto on_axis = with_ops(R"({"fold": {"component": "t", "at": [14, 0], "angle": 60}})", problems);
  auto inside = with_ops(R"({"fold": {"component": "t", "at": [14.2, 0], "angle": 60}})", problems);
  ASSERT_TRUE(on_axis && inside);
  double top_on = -1e9, top_in = -1e9;
  for (const Vec3& p : on_axis->parts[0].mesh.positions) top_on = std::max(top_on, p.z);
  for (const Vec3& p : inside->parts[0].mesh.positions) top_in = std::max(top_in, p.z);
  EXPECT_GT(top_on, 1.0);  // lifted toward the viewer, not folded behind
  EXPECT_NEAR(top_on, top_in, 0.5);
}

TEST(Operations, RefuseCreasesThatCrossAGapOrOnlyTouchACorner) {
  // Across the gap between two arms the line meets the outline twice but runs outside.
  const char* u = R"({"format": "orchid/1", "components": [{"id": "u", "kind": "cutout", "detail": 0.6,
    "outline": [[-10,-10],[10,-10],[10,10],[5,10],[5,-5],[-5,-5],[-5,10],[-10,10]]}], "operations": [
    {"crease": {"component": "u", "line": [[-7, 8], [7, 8]], "side": [8, 8], "angle": 30}}]})";
  Problems problems;
  EXPECT_FALSE(build(u, problems));
  ASSERT_EQ(problems.size(), 1u);
  EXPECT_NE(problems.list()[0].message.find("runs outside the part"), std::string::npos) << problems.list()[0].message;
  // Through one corner of a square and out: one crossing, not two.
  const char* corner = R"({"format": "orchid/1", "components": [{"id": "q", "kind": "cutout",
    "outline": [[0,0],[10,0],[10,10],[0,10]]}], "operations": [
    {"crease": {"component": "q", "line": [[5, 15], [15, 5]], "side": [5, 5], "angle": 30}}]})";
  Problems p2;
  EXPECT_FALSE(build(corner, p2));
  ASSERT_EQ(p2.size(), 1u);
  EXPECT_NE(p2.list()[0].message.find("crosses the outline 1 times"), std::string::npos) << p2.list()[0].message;
}

// A sepal from three strokes, cupped by a modifier, with and without a crease across it.
std::string three_stroke_sepal(const std::string& operations) {
  return R"({"format": "orchid/1", "head": [0, 0], "components": [
    {"id": "s", "kind": "sepal", "snap": false, "axis": [[0, 4], [0, 40]],
     "left": [[0, 4], [-9, 16], [-8, 30], [0, 40]], "right": [[0, 4], [9, 16], [8, 30], [0, 40]],
     "modifiers": [{"across": 0.5, "curve": [[-1, 2], [0, 0], [1, 2]]}]}],
    "operations": [)" + operations + "]}";
}

TEST(BuildFlower, RefusesAThreeStrokePartWithBothEdgesOnOneSide) {
  Problems problems;
  EXPECT_FALSE(build(R"({"format": "orchid/1", "components": [{"id": "p", "kind": "petal",
    "axis": [[0, 0], [20, 0]], "left": [[0, 0], [10, 5], [20, 0]], "right": [[0, 0], [10, 3], [20, 0]]}]})", problems));
  ASSERT_EQ(problems.size(), 1u);
  EXPECT_NE(problems.list()[0].message.find("do not enclose a sheet"), std::string::npos);
}

TEST(Operations, FoldAThreeStrokePartByItsFlatLayoutAndCarryItsWarp) {
  Problems problems;
  auto plain = build(three_stroke_sepal(""), problems);
  auto creased = build(three_stroke_sepal(
      R"({"crease": {"component": "s", "line": [[-20, 25], [20, 25]], "side": [0, 35], "angle": 90}})"), problems);
  ASSERT_TRUE(plain && creased) << format_problem(problems.list().at(0));
  const Part &before = plain->parts[0], &after = creased->parts[0];
  ASSERT_EQ(before.mesh.positions.size(), after.mesh.positions.size());
  ASSERT_EQ(after.folds.size(), 1u);
  const double plane = kLayerGapMetres / 0.001 * default_layer(ComponentKind::Sepal);
  double tip_z = 0;
  for (std::size_t i = 0; i < after.flat.vertices.size(); ++i) {
    const Vec2 p = after.flat.vertices[i];
    if (p.y < 24.9) {
      EXPECT_EQ(after.mesh.positions[i], before.mesh.positions[i]);  // below the crease, untouched
    }
    if (p.y > 25.1) {
      // A hinge at 90 degrees: the flat distance past the crease becomes height, and the
      // cup's lift (toward +z before) now points back down the axis, toward -y.
      const Vec3 q = after.mesh.positions[i], lifted = before.mesh.positions[i];
      EXPECT_NEAR(q.z - plane, p.y - 25, 1e-9);
      EXPECT_NEAR(q.y, 25 - (lifted.z - plane), 1e-9);
      EXPECT_NEAR(q.x, lifted.x, 1e-9);
    }
    tip_z = std::max(tip_z, after.mesh.positions[i].z - plane);
  }
  EXPECT_NEAR(tip_z, 15, 1e-6);  // the tip, 15 past the crease, stands straight up
  for (const Vec3& n : after.mesh.normals) EXPECT_NEAR(length(n), 1, 1e-9);
}

TEST(Operations, CreaseLiftsTheSideAsAHinge) {
  Problems problems;
  auto flower = with_ops(R"({"crease": {"component": "t", "line": [[16, -9], [16, 9]], "side": [20, 0], "angle": 90}})", problems);
  ASSERT_TRUE(flower) << format_problem(problems.list().at(0));
  const Part& part = flower->parts[0];
  ASSERT_EQ(part.creases.size(), 1u);
  ASSERT_EQ(part.creases.back().axis.kind, FoldAxis::Kind::Crease);
  for (std::size_t i = 0; i < part.flat.vertices.size(); ++i)
    if (part.flat.vertices[i].x > 16.5) {
      // A 90-degree hinge stands the piece up: x is back on the crease line.
      EXPECT_NEAR(part.mesh.positions[i].x, 16, 1e-9);
    }
}

}  // namespace
}  // namespace orchid

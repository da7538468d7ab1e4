// Poses about the head: yaw and pitch, the trackball, the rotate operation, mirror copies.
#include "sculpt/pose.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <array>
#include <set>

#include "documents.h"
#include "mesh_checks.h"

namespace orchid {
namespace {

void expect_near(Vec3 a, Vec3 b, double tolerance = 1e-12) {
  EXPECT_NEAR(a.x, b.x, tolerance);
  EXPECT_NEAR(a.y, b.y, tolerance);
  EXPECT_NEAR(a.z, b.z, tolerance);
}

TEST(YawPitch, SwingsRoundTheHeadThenTipsTowardTheViewer) {
  // A part heading along +x has across = heading x view axis = -y.
  const Rotation yaw = *yaw_pitch_rotation({0, -1, 0}, 90, 0);
  expect_near(yaw({1, 0, 0}), {0, 1, 0});  // counter-clockwise, as the viewer sees it
  const Rotation both = *yaw_pitch_rotation({0, -1, 0}, 90, 30);
  expect_near(both({1, 0, 0}), {0, std::cos(M_PI / 6), std::sin(M_PI / 6)});
}

TEST(YawPitch, NeverTwistsAPartAboutItsLength) {
  // The line across a part, in the flower's face, stays in it: the part keeps its width
  // facing the viewer whatever the yaw and pitch (section 8.3's "width-wise rotation").
  for (double heading : {0.0, 0.7, 2.0, 3.5, 5.1})
    for (double yaw : {-150.0, -20.0, 0.0, 45.0, 170.0})
      for (double pitch : {-70.0, -5.0, 25.0, 89.0}) {
        const Vec2 d{std::cos(heading), std::sin(heading)};
        const Rotation r = *yaw_pitch_rotation(cross(Vec3{d.x, d.y, 0}, Vec3{0, 0, 1}) * 3.0, yaw, pitch);
        const Vec3 across = r({-d.y, d.x, 0}), along = r({d.x, d.y, 0});
        EXPECT_NEAR(across.z, 0, 1e-12);
        EXPECT_NEAR(along.z, std::sin(pitch * M_PI / 180), 1e-12);
        EXPECT_NEAR(dot(across, along), 0, 1e-12);
      }
}

TEST(YawPitch, HasNoPitchDirectionForAPartCentredOnTheHead) {
  EXPECT_FALSE(yaw_pitch_rotation({0, 0, 0}, 0, 10).has_value());
  EXPECT_TRUE(yaw_pitch_rotation({0, 0, 0}, 10, 0).has_value());
}

TEST(Trackball, TurnsThePointUnderTheDragOntoTheDragsEnd) {
  const double r = 10;
  // From the ball's pole to halfway out: 30 degrees about +y.
  const Rotation t = trackball_rotation({0, 0}, {5, 0}, r);
  expect_near(t({0, 0, 1}), {0.5, 0, std::sqrt(3.0) / 2});
  expect_near(t({0, 1, 0}), {0, 1, 0});
  // No drag, no turn.
  expect_near(trackball_rotation({3, 4}, {3, 4}, r)({1, 2, 3}), {1, 2, 3});
  // The ball and Bell's sheet meet at r / sqrt 2: no jump in the turn across it.
  const double rim = r / std::sqrt(2.0);
  const Vec3 inside = trackball_rotation({0, 0}, {rim - 1e-7, 0}, r)({0, 0, 1});
  const Vec3 outside = trackball_rotation({0, 0}, {rim + 1e-7, 0}, r)({0, 0, 1});
  EXPECT_NEAR(length(inside - outside), 0, 1e-6);
  // Far beyond the rim the turn nears, but never reaches, 90 degrees.
  EXPECT_GT(trackball_rotation({0, 0}, {1e6, 0}, r)({0, 0, 1}).x, 0.999);
}

using test::build;
using test::kParts;
using test::with_ops;
using test::part_named;
using test::sorted_positions;

TEST(Mirror, CopiesThePartAboutTheHeadsVerticalAndKeepsItCounterClockwise) {
  Problems problems;
  auto f = with_ops(kParts, R"({"mirror": {"component": "s", "as": "s2"}}, {"mirror": {"component": "s2", "as": "s3"}})", problems);
  ASSERT_TRUE(f) << format_problem(problems.list().at(0));
  const Part &s = part_named(*f, "s"), &s2 = part_named(*f, "s2"), &s3 = part_named(*f, "s3");
  ASSERT_EQ(s2.mesh.positions.size(), s.mesh.positions.size());
  for (std::size_t i = 0; i < s.mesh.positions.size(); ++i) {
    // s's first ring vertex stays first; the rest of the ring runs backwards.
    const std::size_t ring = s.flat.boundary_count;
    const std::size_t j = i == 0 || i >= ring ? i : ring - i;
    const Vec3 p = s.mesh.positions[i], q = s2.mesh.positions[j];
    EXPECT_NEAR(q.x, 2 * 1.0 - p.x, 1e-12);
    EXPECT_NEAR(q.y, p.y, 1e-12);
    EXPECT_GT(q.z, p.z);  // the copy has a plane of its own, in front of the original's
    EXPECT_NEAR(s2.mesh.normals[j].x, -s.mesh.normals[i].x, 1e-12);
  }
  for (const Triangle& t : s2.flat.triangles) {
    const auto& v = s2.flat.vertices;
    EXPECT_GT(cross(v[t[1]] - v[t[0]], v[t[2]] - v[t[0]]), 0);
  }
  for (const Triangle& t : s2.mesh.triangles) {  // faces the viewer still
    const auto& v = s2.mesh.positions;
    EXPECT_GT(cross(v[t[1]] - v[t[0]], v[t[2]] - v[t[0]]).z, 0);
  }
  EXPECT_EQ(s2.analysis.axes.size(), s.analysis.axes.size());
  // Mirrored twice: the original's layout, vertex for vertex.
  EXPECT_EQ(s3.flat.vertices.size(), s.flat.vertices.size());
  for (std::size_t i = 0; i < s.flat.vertices.size(); ++i) {
    EXPECT_NEAR(s3.flat.vertices[i].x, s.flat.vertices[i].x, 1e-12);
    EXPECT_NEAR(s3.flat.vertices[i].y, s.flat.vertices[i].y, 1e-12);
  }
  EXPECT_EQ(s3.mesh.triangles, s.mesh.triangles);
}

TEST(Mirror, CopiesEveryKindOfSurfaceWithItsFacesStillOutward) {
  Problems problems;
  auto f = build(R"({"format": "orchid/1", "head": [0, 0], "components": [
    {"id": "t", "kind": "petal", "axis": [[-3, 0], [-30, 4]], "left": [[-3, 0], [-15, -6], [-30, 4]],
     "right": [[-3, 0], [-15, 9], [-30, 4]], "modifiers": [{"across": 0.5, "curve": [[-1, 2], [0, 0], [1, 2]]}]},
    {"id": "c", "kind": "column", "outline": [[-5, 1], [-1, 1], [-1, -6], [-3, -8], [-5, -6]]},
    {"id": "l", "kind": "labellum", "profile": [[-9, -3], [-9, -12], [-5, -16], [-2, -12], [-2, -3]]}],
    "operations": [{"crease": {"component": "t", "line": [[-20, -20], [-20, 20]], "side": [-25, 4], "angle": 40}},
                   {"mirror": {"component": "t", "as": "t2"}}, {"mirror": {"component": "c", "as": "c2"}},
                   {"mirror": {"component": "l", "as": "l2"}}]})", problems);
  ASSERT_TRUE(f) << format_problem(problems.list().at(0));
  for (const char* id : {"t", "c", "l"}) {
    const Part &a = part_named(*f, id), &b = part_named(*f, std::string(id) + "2");
    auto mirrored = sorted_positions(a.mesh, f->head.x), got = sorted_positions(b.mesh);
    ASSERT_EQ(mirrored.size(), got.size()) << id;
    const double dz = got[0][2] - mirrored[0][2];
    for (std::size_t i = 0; i < got.size(); ++i) {
      EXPECT_NEAR(got[i][0], mirrored[i][0], 1e-9) << id;
      EXPECT_NEAR(got[i][1], mirrored[i][1], 1e-9) << id;
      EXPECT_NEAR(got[i][2] - mirrored[i][2], dz, 1e-9) << id;
    }
    // Each face turns the way its vertices' normals say, in the copy as in the original.
    // (But for the few straddling the crease of the cupped petal: the crease is not an
    // edge of the mesh, and the cup's lift turns with the sheet right past it, which
    // turns over some of the thin triangles of a petal's rows along its strokes: under 1%.)
    std::size_t agree[2] = {0, 0};
    for (int k = 0; k < 2; ++k) {
      const Part& part = k ? b : a;
      for (const Triangle& t : part.mesh.triangles) {
        const auto& p = part.mesh.positions;
        const Vec3 face = cross(p[t[1]] - p[t[0]], p[t[2]] - p[t[0]]);
        const Vec3 n = part.mesh.normals[t[0]] + part.mesh.normals[t[1]] + part.mesh.normals[t[2]];
        agree[k] += dot(face, n) > 0;
      }
    }
    EXPECT_EQ(agree[0], agree[1]) << id;
    EXPECT_GE(agree[0] + (std::string(id) == "t" ? a.mesh.triangles.size() / 100 : 0), a.mesh.triangles.size()) << id;
  }
}

TEST(Mirror, LeavesTheFoldRecordsAndCreasesWithTheOriginal) {
  Problems problems;
  auto f = with_ops(kParts, R"({"crease": {"component": "s", "line": [[12, -5], [12, 9]], "side": [16, 3], "angle": 30}},
                               {"mirror": {"component": "s", "as": "s2"}})", problems);
  ASSERT_TRUE(f) << format_problem(problems.list().at(0));
  const Part &s = part_named(*f, "s"), &s2 = part_named(*f, "s2");
  EXPECT_EQ(s.creases.size(), 1u);
  EXPECT_EQ(s.folds.size(), 1u);
  EXPECT_TRUE(s2.creases.empty());
  EXPECT_TRUE(s2.folds.empty());
  EXPECT_EQ(fold_sites(s2).axes.size(), s2.analysis.axes.size());
  EXPECT_EQ(fold_sites(s).axes.size(), s.analysis.axes.size() + 1);
}

TEST(RequestedRotation, TakesTheTrackballOnABallAsLargeAsThePartsReach) {
  Problems problems;
  auto doc = test::read(std::string(kParts) + R"({"rotate": {"component": "s", "trackball": {"from": [1, 2], "to": [6, 2]}}},
    {"rotate": {"component": "s", "yaw": 90}}]})", problems);
  ASSERT_TRUE(doc);
  Part part;
  part.mesh.positions = {{1, 12, 0}, {1, 2, 0}};  // a reach of 10 from the head (1, 2)
  const auto ball = requested_rotation(doc->operations[0], std::get<RotateOp>(doc->operations[0].action), part, {1, 2},
                                       problems);
  ASSERT_TRUE(ball);
  expect_near((*ball)({0, 0, 1}), trackball_rotation({0, 0}, {5, 0}, 10)({0, 0, 1}));
  // A yaw needs no direction; a pitch does, and is refused at the operation without one.
  EXPECT_TRUE(requested_rotation(doc->operations[1], RotateOp{90, 0, {}}, part, {1, 2}, problems));
  EXPECT_FALSE(requested_rotation(doc->operations[1], RotateOp{0, 10, {}}, part, {1, 2}, problems));
  ASSERT_EQ(problems.size(), 1u);
  EXPECT_NE(problems.list()[0].message.find("no direction to tip it in"), std::string::npos);
}

TEST(Rotate, PitchesAddUpAndNeedADirection) {
  Problems problems;
  auto twice = with_ops(kParts, R"({"rotate": {"component": "s", "pitch": 100}}, {"rotate": {"component": "s", "pitch": 30}})", problems);
  auto once = with_ops(kParts, R"({"rotate": {"component": "s", "pitch": 130}})", problems);
  ASSERT_TRUE(twice && once);
  const Part &a = part_named(*twice, "s"), &b = part_named(*once, "s");
  for (std::size_t i = 0; i < a.mesh.positions.size(); ++i)
    EXPECT_NEAR(length(a.mesh.positions[i] - b.mesh.positions[i]), 0, 1e-9);
  // A square centred on the head has no direction to pitch in, however it is rounded.
  Problems centred;
  auto doc = test::read(R"({"format": "orchid/1", "head": [0, 0], "components": [
    {"id": "q", "kind": "cutout", "outline": [[-1, -1], [1, -1], [1.0001, 1], [-1, 1]]}],
    "operations": [{"rotate": {"component": "q", "pitch": 60}}]})", centred);
  ASSERT_TRUE(doc);
  EXPECT_FALSE(build_flower(*doc, centred));
  ASSERT_EQ(centred.size(), 1u);
  EXPECT_NE(centred.list()[0].message.find("centred on the head"), std::string::npos);
}

TEST(Rotate, TurnsAPartAboutTheHeadAndLeavesTheOthers) {
  Problems problems;
  auto still = with_ops(kParts, "", problems);
  auto turned = with_ops(kParts, R"({"rotate": {"component": "s", "yaw": 30, "pitch": 40}})", problems);
  ASSERT_TRUE(still && turned);
  const Part &a = part_named(*still, "s"), &b = part_named(*turned, "s");
  const Vec3 head{1, 2, 0};
  double tip = 0;
  for (std::size_t i = 0; i < a.mesh.positions.size(); ++i) {
    EXPECT_NEAR(length(b.mesh.positions[i] - head), length(a.mesh.positions[i] - head), 1e-9);
    tip = std::max(tip, b.mesh.positions[i].z);
  }
  EXPECT_GT(tip, 5);  // tipped toward the viewer
  EXPECT_EQ(part_named(*turned, "p").mesh.positions, part_named(*still, "p").mesh.positions);
  // A trackball drag from the tip toward the head tips it toward the viewer too.
  auto dragged = with_ops(kParts, R"({"rotate": {"component": "s", "trackball": {"from": [20, 3], "to": [12, 3]}}})", problems);
  ASSERT_TRUE(dragged);
  double dragged_tip = 0;
  for (const Vec3& p : part_named(*dragged, "s").mesh.positions) dragged_tip = std::max(dragged_tip, p.z);
  EXPECT_GT(dragged_tip, 5);
}

}  // namespace
}  // namespace orchid

#include "surface/column.h"
#include "surface/column_layout.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <map>
#include <set>
#include <string>

#include "column_shapes.h"
#include "cutout/cutout_surface.h"
#include "cutout/fold_analysis.h"
#include "preprocess/outline.h"
#include "shapes.h"

namespace orchid {
namespace {

using test::Shape;
using test::shapes;

// An outline through the real pipeline: prepared, meshed, triangulated as Teddy does,
// inflated.
struct Column {
  FlatMesh flat;
  TeddyTriangulation teddy;
  Mesh3 body;
};

// `cutout_layout`: inflate a cutout's mesh instead of the column's own layout.
Column inflate(const std::vector<Vec2>& outline, double spacing, double plane_z = 0, double back = 0.25,
               bool cutout_layout = false) {
  auto prepared = prepare_outline(outline, spacing);
  EXPECT_TRUE(std::holds_alternative<PreparedOutline>(prepared));
  const PreparedOutline& p = std::get<PreparedOutline>(prepared);
  Column c;
  c.flat = cutout_layout ? build_cutout_surface(p.ring, p.spacing) : column_layout(p.ring, p.spacing);
  c.teddy = teddy_triangulation(p.ring);
  c.body = build_column(c.flat, c.teddy, plane_z, back);
  return c;
}

// Every triangle has three distinct vertices, every undirected edge is used by exactly
// two triangles in opposite directions, every vertex is used and its triangles make one
// fan around it, and V - E + F = 2: a closed, connected surface of genus 0.
::testing::AssertionResult is_closed_manifold(const Mesh3& m) {
  std::map<std::pair<std::uint32_t, std::uint32_t>, int> directed;
  for (const Triangle& t : m.triangles) {
    for (std::uint32_t i : t)
      if (i >= m.positions.size()) return ::testing::AssertionFailure() << "index " << i << " out of range";
    if (t[0] == t[1] || t[1] == t[2] || t[2] == t[0]) return ::testing::AssertionFailure() << "degenerate triangle";
    for (int k = 0; k < 3; ++k) ++directed[{t[k], t[(k + 1) % 3]}];
  }
  for (const auto& [e, n] : directed) {
    if (n != 1)
      return ::testing::AssertionFailure()
             << "edge " << e.first << "-" << e.second << " used " << n << " times one way";
    if (!directed.count({e.second, e.first}))
      return ::testing::AssertionFailure() << "edge " << e.first << "-" << e.second << " has no opposite";
  }
  // Around vertex v, each triangle (v, a, b) links a to b: one cycle through them all.
  std::vector<std::map<std::uint32_t, std::uint32_t>> link(m.positions.size());
  for (const Triangle& t : m.triangles)
    for (int k = 0; k < 3; ++k) link[t[k]][t[(k + 1) % 3]] = t[(k + 2) % 3];
  for (std::size_t v = 0; v < link.size(); ++v) {
    if (link[v].empty()) return ::testing::AssertionFailure() << "vertex " << v << " unused";
    std::size_t steps = 0;
    std::uint32_t at = link[v].begin()->first;
    do {
      const auto next = link[v].find(at);
      if (next == link[v].end()) return ::testing::AssertionFailure() << "vertex " << v << ": open fan";
      at = next->second, ++steps;
    } while (at != link[v].begin()->first && steps <= link[v].size());
    if (steps != link[v].size()) return ::testing::AssertionFailure() << "vertex " << v << ": more than one fan";
  }
  const long euler = static_cast<long>(m.positions.size()) - static_cast<long>(directed.size() / 2) +
                     static_cast<long>(m.triangles.size());
  if (euler != 2) return ::testing::AssertionFailure() << "V - E + F = " << euler;
  return ::testing::AssertionSuccess();
}

double signed_volume(const Mesh3& m) {
  double v = 0;
  for (const Triangle& t : m.triangles) v += dot(m.positions[t[0]], cross(m.positions[t[1]], m.positions[t[2]])) / 6;
  return v;
}

// The flat vertex nearest p.
std::size_t nearest_vertex(const FlatMesh& flat, Vec2 p) {
  std::size_t best = 0;
  for (std::size_t i = 1; i < flat.vertices.size(); ++i)
    if (distance(flat.vertices[i], p) < distance(flat.vertices[best], p)) best = i;
  return best;
}

// The edges of `flat` that join two ring vertices not next to each other on the ring.
std::set<std::pair<std::uint32_t, std::uint32_t>> chords(const FlatMesh& flat) {
  std::set<std::pair<std::uint32_t, std::uint32_t>> out;
  const std::size_t n = flat.boundary_count;
  for (const Triangle& t : flat.triangles)
    for (int k = 0; k < 3; ++k) {
      const std::uint32_t u = std::min(t[k], t[(k + 1) % 3]), v = std::max(t[k], t[(k + 1) % 3]);
      if (v < n && v - u != 1 && !(u == 0 && v == n - 1)) out.insert({u, v});
    }
  return out;
}

TEST(BuildColumn, IsAClosedManifoldBodyWithNoSeam) {
  for (const Shape& s : shapes()) {
    SCOPED_TRACE(s.name);
    const Column c = inflate(s.outline, s.spacing);
    EXPECT_TRUE(is_closed_manifold(c.body));
  }
}

TEST(BuildColumn, FacesOutward) {
  for (const Shape& s : shapes()) {
    SCOPED_TRACE(s.name);
    const Column c = inflate(s.outline, s.spacing, 2.0);
    EXPECT_GT(signed_volume(c.body), 0);
    // Interior vertices: the front's normals look toward the viewer, the back's away.
    const std::size_t front = c.body.positions.size() - (c.body.positions.size() - c.flat.boundary_count) / 2;
    for (std::size_t i = c.flat.boundary_count; i < front; ++i)
      EXPECT_GT(c.body.normals[i].z, 0) << "front vertex " << i;
    for (std::size_t i = front; i < c.body.positions.size(); ++i)
      EXPECT_LT(c.body.normals[i].z, 0) << "back vertex " << i;
  }
}

TEST(BuildColumn, RisesAsHighAsTheRadiusAtTheCentreOfADisc) {
  const double r = 6, plane_z = 1.5, back = 0.4;
  const Column c = inflate(test::circle(200, r), 0.4, plane_z, back);
  ASSERT_TRUE(chords(c.flat).empty());  // so the back copy of vertex i is at V + i - boundary_count
  const std::size_t centre = nearest_vertex(c.flat, {0, 0});
  ASSERT_GE(centre, c.flat.boundary_count);
  const double front = c.body.positions[centre].z - plane_z;
  EXPECT_NEAR(front, r, 0.1 * r);
  const std::size_t back_copy = c.flat.vertices.size() + centre - c.flat.boundary_count;
  EXPECT_EQ(c.body.positions[back_copy].x, c.flat.vertices[centre].x);
  EXPECT_EQ(c.body.positions[back_copy].y, c.flat.vertices[centre].y);
  EXPECT_NEAR(plane_z - c.body.positions[back_copy].z, back * front, 1e-12);
}

TEST(BuildColumn, HasACircularCrossSectionOfTheHalfWidthAcrossAStrip) {
  // A rectangle 10w x 2w: across its middle the height is sqrt(w^2 - y^2), y measured
  // from the strip's centre line, so w on that line.
  const double w = 1.5;
  const Column c = inflate(test::rectangle(10 * w, 2 * w), 0.25);
  const std::size_t middle = nearest_vertex(c.flat, {5 * w, w});
  EXPECT_NEAR(c.body.positions[middle].z, w, 0.1 * w);
  std::size_t across = 0;
  for (std::size_t i = 0; i < c.flat.vertices.size(); ++i) {
    const Vec2 p = c.flat.vertices[i];
    if (std::fabs(p.x - 5 * w) > 0.5 * w) continue;
    const double y = p.y - w;
    EXPECT_NEAR(c.body.positions[i].z, std::sqrt(std::max(0.0, w * w - y * y)), 0.1 * w) << "at y = " << p.y;
    ++across;
  }
  EXPECT_GT(across, 20u);
}

TEST(BuildColumn, KeepsTheFlatVerticesFirstAndTheRingOnThePlane) {
  const double plane_z = -3.25;
  for (const Shape& s : shapes()) {
    SCOPED_TRACE(s.name);
    const Column c = inflate(s.outline, s.spacing, plane_z);
    ASSERT_GE(c.body.positions.size(), c.flat.vertices.size());
    for (std::size_t i = 0; i < c.flat.vertices.size(); ++i) {
      EXPECT_EQ(c.body.positions[i].x, c.flat.vertices[i].x);
      EXPECT_EQ(c.body.positions[i].y, c.flat.vertices[i].y);
      if (i < c.flat.boundary_count) {
        EXPECT_EQ(c.body.positions[i].z, plane_z) << "ring vertex " << i;
      } else {
        EXPECT_GT(c.body.positions[i].z, plane_z) << "interior vertex " << i;
      }
    }
  }
}

TEST(BuildColumn, SplitsTheChordsOfTheEarsAtCornersAndRaisesTheirMidpoints) {
  // Right-angled corners leave ears in a cutout's mesh (the column's own layout has a
  // collar instead): triangles of three ring vertices whose third edge is a chord.
  // Unsplit, front and back would meet along it.
  const Column c = inflate(test::rectangle(15, 3), 0.3, 0, 0.25, true);
  const auto chord_set = chords(c.flat);
  ASSERT_FALSE(chord_set.empty());
  const std::size_t v = c.flat.vertices.size(), n = c.flat.boundary_count, m = chord_set.size();
  ASSERT_EQ(c.body.positions.size(), (v + m) + (v - n + m));
  for (std::size_t j = v; j < v + m; ++j) {
    const Vec2 p{c.body.positions[j].x, c.body.positions[j].y};
    bool at_a_chord_midpoint = false;
    for (const auto& [a, b] : chord_set)
      at_a_chord_midpoint |= distance(p, (c.flat.vertices[a] + c.flat.vertices[b]) * 0.5) < 1e-12;
    EXPECT_TRUE(at_a_chord_midpoint) << "vertex " << j;
    EXPECT_GT(c.body.positions[j].z, 0);
  }
}

TEST(BuildColumn, HasFiniteNonNegativeHeightsAndUnitNormals) {
  const double plane_z = 0.5;
  for (const Shape& s : shapes()) {
    SCOPED_TRACE(s.name);
    const Column c = inflate(s.outline, s.spacing, plane_z);
    const Mesh3& m = c.body;
    ASSERT_EQ(m.normals.size(), m.positions.size());
    ASSERT_EQ(m.uvs.size(), m.positions.size());
    const std::size_t front = m.positions.size() - (m.positions.size() - c.flat.boundary_count) / 2;
    for (std::size_t i = 0; i < m.positions.size(); ++i) {
      ASSERT_TRUE(std::isfinite(m.positions[i].z)) << "vertex " << i;
      if (i < front) {
        EXPECT_GE(m.positions[i].z, plane_z) << "vertex " << i;
      } else {
        EXPECT_LE(m.positions[i].z, plane_z) << "vertex " << i;
      }
      EXPECT_NEAR(length(m.normals[i]), 1, 1e-9) << "vertex " << i;
      EXPECT_GE(m.uvs[i].x, 0);
      EXPECT_LE(m.uvs[i].x, 1);
      EXPECT_GE(m.uvs[i].y, 0);
      EXPECT_LE(m.uvs[i].y, 1);
    }
  }
}

TEST(BuildColumn, IsDeterministic) {
  const Shape s = shapes()[4];
  const Column a = inflate(s.outline, s.spacing), b = inflate(s.outline, s.spacing);
  ASSERT_EQ(a.body.positions.size(), b.body.positions.size());
  for (std::size_t i = 0; i < a.body.positions.size(); ++i) EXPECT_EQ(a.body.positions[i], b.body.positions[i]);
  EXPECT_EQ(a.body.triangles, b.body.triangles);
  // And from the same inputs twice, not only from two identical pipelines.
  const Mesh3 again = build_column(a.flat, a.teddy, 0);
  for (std::size_t i = 0; i < a.body.positions.size(); ++i) EXPECT_EQ(again.positions[i], a.body.positions[i]);
}

TEST(BuildColumn, InflatesAFoldAnalysisAsTheTeddyTriangulationItIs) {
  // The flower passes its fold analysis: the same body as from the triangulation alone.
  for (const Shape& s : shapes()) {
    SCOPED_TRACE(s.name);
    const Column c = inflate(s.outline, s.spacing, 0.5);
    const FoldAnalysis analysis = analyze_folds(c.teddy.mesh.vertices, {0, 0});
    const Mesh3 body = build_column(c.flat, analysis, 0.5);
    EXPECT_EQ(body.triangles, c.body.triangles);
    ASSERT_EQ(body.positions.size(), c.body.positions.size());
    for (std::size_t i = 0; i < body.positions.size(); ++i) EXPECT_EQ(body.positions[i], c.body.positions[i]);
  }
}

}  // namespace
}  // namespace orchid

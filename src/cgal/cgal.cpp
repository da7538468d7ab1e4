// Everything orchidc asks of CGAL (Epick kernel), in the one translation unit that
// includes it, since it costs ~15 s of compile time per unit (DESIGN.md section 2): the
// constrained Delaunay triangulation of cgal/triangulate.h (sculpture paper section
// 6.1, the cutout surface, and 6.6, level of detail) and the simplicity test of
// cgal/ring_is_simple.h. Built as its own target, with CGAL's flags private to it.
#include "cgal/ring_is_simple.h"
#include "cgal/triangulate.h"

#include <CGAL/Constrained_Delaunay_triangulation_2.h>
#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Polygon_2_algorithms.h>
#include <CGAL/Triangulation_face_base_with_info_2.h>
#include <CGAL/Triangulation_vertex_base_with_info_2.h>

#include <algorithm>
#include <cstdint>
#include <deque>
#include <map>
#include <utility>

namespace orchid {
namespace {

using K = CGAL::Exact_predicates_inexact_constructions_kernel;
using Vb = CGAL::Triangulation_vertex_base_with_info_2<std::uint32_t, K>;
// Face info: nesting level, -1 until visited by mark_inside.
using Fb = CGAL::Triangulation_face_base_with_info_2<int, K, CGAL::Constrained_triangulation_face_base_2<K>>;
using Tds = CGAL::Triangulation_data_structure_2<Vb, Fb>;
using Cdt = CGAL::Constrained_Delaunay_triangulation_2<K, Tds, CGAL::No_constraint_intersection_tag>;
using Point = K::Point_2;

// Nesting level of each face: 0 outside, 1 inside the outline. A breadth-first walk
// from the infinite face that only steps up a level across a constrained edge.
void mark_inside(Cdt& cdt) {
  for (auto f = cdt.all_faces_begin(); f != cdt.all_faces_end(); ++f) f->info() = -1;
  std::deque<std::pair<Cdt::Face_handle, int>> frontier{{cdt.infinite_face(), 0}};
  std::deque<std::pair<Cdt::Face_handle, int>> next_level;
  while (!frontier.empty()) {
    while (!frontier.empty()) {
      auto [f, level] = frontier.front();
      frontier.pop_front();
      if (f->info() != -1) continue;
      f->info() = level;
      for (int i = 0; i < 3; ++i) {
        Cdt::Face_handle n = f->neighbor(i);
        if (n->info() != -1) continue;
        if (cdt.is_constrained({f, i}))
          next_level.push_back({n, level + 1});
        else
          frontier.push_back({n, level});
      }
    }
    std::swap(frontier, next_level);
  }
}

FlatMesh collect(Cdt& cdt, const std::vector<Vec2>& ring, const std::vector<Vec2>& interior) {
  mark_inside(cdt);
  FlatMesh mesh;
  mesh.vertices = ring;
  mesh.vertices.insert(mesh.vertices.end(), interior.begin(), interior.end());
  mesh.boundary_count = ring.size();
  for (auto f = cdt.finite_faces_begin(); f != cdt.finite_faces_end(); ++f) {
    if (f->info() % 2 != 1) continue;
    Triangle t{f->vertex(0)->info(), f->vertex(1)->info(), f->vertex(2)->info()};
    std::rotate(t.begin(), std::min_element(t.begin(), t.end()), t.end());
    mesh.triangles.push_back(t);
  }
  // Sorted, for an order that does not depend on CGAL's internals. Indices below 2^21
  // pack into one 64-bit key, which sorts several times faster than the arrays.
  if (mesh.vertices.size() < (1u << 21)) {
    std::vector<std::uint64_t> keys;
    keys.reserve(mesh.triangles.size());
    for (const Triangle& t : mesh.triangles)
      keys.push_back(std::uint64_t{t[0]} << 42 | std::uint64_t{t[1]} << 21 | std::uint64_t{t[2]});
    std::sort(keys.begin(), keys.end());
    for (std::size_t i = 0; i < keys.size(); ++i)
      mesh.triangles[i] = {static_cast<std::uint32_t>(keys[i] >> 42), static_cast<std::uint32_t>(keys[i] >> 21 & 0x1FFFFF),
                           static_cast<std::uint32_t>(keys[i] & 0x1FFFFF)};
  } else {
    std::sort(mesh.triangles.begin(), mesh.triangles.end());
  }
  return mesh;
}

std::vector<std::pair<Point, std::uint32_t>> with_indices(const std::vector<Vec2>& ring,
                                                          const std::vector<Vec2>& interior) {
  std::vector<std::pair<Point, std::uint32_t>> points;
  points.reserve(ring.size() + interior.size());
  for (const Vec2& p : ring) points.push_back({Point(p.x, p.y), static_cast<std::uint32_t>(points.size())});
  for (const Vec2& p : interior) points.push_back({Point(p.x, p.y), static_cast<std::uint32_t>(points.size())});
  return points;
}

}  // namespace

bool ring_is_simple(const std::vector<Vec2>& ring) {
  std::vector<Point> points;
  points.reserve(ring.size());
  for (const Vec2& p : ring) points.emplace_back(p.x, p.y);
  return CGAL::is_simple_2(points.begin(), points.end(), K());
}

FlatMesh triangulate_ring(const std::vector<Vec2>& ring, const std::vector<Vec2>& interior) {
  Cdt cdt;
  const auto points = with_indices(ring, interior);
  // Spatially sorted insertion of every point, each tagged with its index.
  cdt.insert(points.begin(), points.end());
  std::vector<Cdt::Vertex_handle> handles(points.size());
  for (auto v = cdt.finite_vertices_begin(); v != cdt.finite_vertices_end(); ++v) handles[v->info()] = v;
  for (std::size_t i = 0; i < ring.size(); ++i) cdt.insert_constraint(handles[i], handles[(i + 1) % ring.size()]);
  return collect(cdt, ring, interior);
}

FlatMesh triangulate_ring_as_polyline_constraint(const std::vector<Vec2>& ring) {
  Cdt cdt;
  std::vector<Point> points;
  points.reserve(ring.size());
  for (const Vec2& p : ring) points.emplace_back(p.x, p.y);
  cdt.insert_constraint(points.begin(), points.end(), /*close=*/true);
  // Recover each vertex's ring index from its coordinates (the points are distinct).
  std::map<std::pair<double, double>, std::uint32_t> index;
  for (std::size_t i = 0; i < ring.size(); ++i) index[{ring[i].x, ring[i].y}] = static_cast<std::uint32_t>(i);
  for (auto v = cdt.finite_vertices_begin(); v != cdt.finite_vertices_end(); ++v)
    v->info() = index.at({v->point().x(), v->point().y()});
  return collect(cdt, ring, {});
}

}  // namespace orchid

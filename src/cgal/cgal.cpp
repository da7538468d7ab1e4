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
#include <optional>
#include <stdexcept>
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
// from the infinite face that only steps up a level across an edge `bounds` names (the
// constrained edges, or only the outline's where hinges are constrained too).
template <class Bounds>
void mark_inside(Cdt& cdt, Bounds&& bounds) {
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
        if (bounds(f, i))
          next_level.push_back({n, level + 1});
        else
          frontier.push_back({n, level});
      }
    }
    std::swap(frontier, next_level);
  }
}

// The faces mark_inside put at an odd level, as a FlatMesh of `vertices` whose first
// `boundary_count` are the ring.
FlatMesh odd_faces(Cdt& cdt, std::vector<Vec2> vertices, std::size_t boundary_count) {
  FlatMesh mesh;
  mesh.vertices = std::move(vertices);
  mesh.boundary_count = boundary_count;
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

FlatMesh collect(Cdt& cdt, const std::vector<Vec2>& ring, const std::vector<Vec2>& interior) {
  mark_inside(cdt, [&](Cdt::Face_handle f, int i) { return cdt.is_constrained({f, i}); });
  std::vector<Vec2> vertices = ring;
  vertices.insert(vertices.end(), interior.begin(), interior.end());
  return odd_faces(cdt, std::move(vertices), ring.size());
}

std::vector<std::pair<Point, std::uint32_t>> with_indices(const std::vector<Vec2>& ring,
                                                          const std::vector<Vec2>& interior) {
  std::vector<std::pair<Point, std::uint32_t>> points;
  points.reserve(ring.size() + interior.size());
  for (const Vec2& p : ring) points.push_back({Point(p.x, p.y), static_cast<std::uint32_t>(points.size())});
  for (const Vec2& p : interior) points.push_back({Point(p.x, p.y), static_cast<std::uint32_t>(points.size())});
  return points;
}

// Every point inserted (spatially sorted), each tagged with its index; their handles by index.
std::vector<Cdt::Vertex_handle> insert_points(Cdt& cdt, const std::vector<Vec2>& points) {
  const auto tagged = with_indices(points, {});
  cdt.insert(tagged.begin(), tagged.end());
  std::vector<Cdt::Vertex_handle> handles(tagged.size());
  for (auto v = cdt.finite_vertices_begin(); v != cdt.finite_vertices_end(); ++v) handles[v->info()] = v;
  return handles;
}

// Whether the edge (f, i) joins two points that follow one another on the outline loop,
// `next[k]` being the point after point k (kNone off the outline).
constexpr std::uint32_t kNone = UINT32_MAX;
bool on_outline(Cdt::Face_handle f, int i, const std::vector<std::uint32_t>& next) {
  const std::uint32_t u = f->vertex(Cdt::cw(i))->info(), v = f->vertex(Cdt::ccw(i))->info();
  return next[u] == v || next[v] == u;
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

std::optional<FlatMesh> triangulate_with_hinges(const HingedSheet& sheet) {
  const std::size_t n = sheet.points.size();
  std::vector<std::uint32_t> next(n, kNone);
  for (std::size_t k = 0; k < sheet.outline.size(); ++k)
    next[sheet.outline[k]] = sheet.outline[(k + 1) % sheet.outline.size()];
  Cdt cdt;
  try {
    const std::vector<Cdt::Vertex_handle> handles = insert_points(cdt, sheet.points);
    // A point listed twice shares one vertex: its index then is not its own.
    for (std::size_t k = 0; k < n; ++k)
      if (handles[k] == Cdt::Vertex_handle() || handles[k]->info() != k) return std::nullopt;
    for (std::size_t k = 0; k < n; ++k)
      if (next[k] != kNone) cdt.insert_constraint(handles[k], handles[next[k]]);
    for (const auto& [u, v] : sheet.hinges) cdt.insert_constraint(handles[u], handles[v]);
  } catch (const std::exception&) {  // constraints that cross: a hinge set it cannot take
    return std::nullopt;
  }
  mark_inside(cdt, [&](Cdt::Face_handle f, int i) { return cdt.is_constrained({f, i}) && on_outline(f, i, next); });
  return odd_faces(cdt, sheet.points, sheet.ring_size);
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

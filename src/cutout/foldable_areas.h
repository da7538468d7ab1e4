// Foldable areas (sculpture paper Fig. 11 e): the two sides of each fold axis, nested
// one inside another, and the smallest-on-top pick of an area under a point.
#pragma once

#include <cstddef>
#include <cstdint>
#include <optional>
#include <vector>

#include "cutout/fold_axes.h"
#include "geometry/mesh.h"
#include "geometry/vec.h"

namespace orchid {

// One side of an axis: what the axis and the silhouette walk from `from` to `to`
// (counter-clockwise) enclose. Stored as that stretch of the ring, not as a list of
// triangles or points, so that many nested areas cost O(1) each.
struct FoldableArea {
  int axis = 0;
  int parent = -1;  // the smallest area that strictly contains this one (-1: none)
  double area = 0;
  std::size_t triangles = 0;                   // of the boundary-only mesh inside it
  bool whole = false;                          // the whole part (the default axis's, when nothing is short of it)
  std::uint32_t ring_begin = 0, ring_end = 0;  // else: the ring vertices from begin round to end
  // A crease's piece starts and ends between ring vertices: its whole polygon.
  std::vector<Vec2> polygon;
  // The default axis's side (Fig. 10): +1 if the area is all of the part strictly left
  // of its axis line (from -> to), -1 right of it; 0 for every other area. Its `polygon`
  // is then the part clipped to that side (pieces joined along the axis line where the
  // line crosses the outline more than twice), and its ring stretch the shortest one
  // holding every ring vertex on that side (more, between pieces).
  int side = 0;
};

// The areas of `axes` (each with ring ends a and b) over `ring`: for each axis in turn,
// the side from a round to b, then the side from b round to a, "using the original
// (non-pruned) set of triangles". Each area's parent is the smallest area (by area) whose
// stretch of the ring holds its own and which is larger; of equals, the first. Areas
// and triangle counts come from prefix sums, so each side costs O(1), and the nesting
// O(areas^2).
std::vector<FoldableArea> foldable_areas(const std::vector<Vec2>& ring, const std::vector<FoldAxis>& axes);

// The one area of the default axis (axis 0): the whole part, every one of `mesh`'s
// triangles (the boundary-only triangulation of the ring).
FoldableArea whole_part(const FlatMesh& mesh);

// The one area of the default axis `axis` (axis 0; Fig. 10, DESIGN.md section 3: "the
// default axis folds the side toward the point farthest from the head; the other side
// stays"): all of the part on the side of the axis line that `toward` lies on, as a sheet
// folded along a straight line across it turns everything beyond the line, however many
// times the line crosses the outline. Ring vertices on the line stay. Its triangles are
// those of `mesh` (the boundary-only triangulation of the ring) with a corner on that
// side: those the fold moves, wholly or in part (the line is no edge of theirs). The whole part (whole_part) when no ring vertex lies on the other side, or
// when `toward` lies on the line. O(ring + triangles).
FoldableArea default_area(const FlatMesh& mesh, const FoldAxis& axis, Vec2 toward);

// Whether ring vertex i lies in the stretch of the ring an area's silhouette walk takes
// (for the default axis's side, the stretch from its first ring vertex to its last).
bool area_holds_ring_vertex(const FoldableArea& area, std::uint32_t i, std::size_t ring_size);

// The polygon of an area over `ring`: its stretch of the ring closed by its axis (or a
// crease's polygon, or the whole ring).
std::vector<Vec2> area_perimeter(const std::vector<Vec2>& ring, const FoldableArea& area);

// The smallest of `areas` of positive area (the first of equals; creases' pieces are
// not picked) whose stretch of the ring holds the three corners of the triangle of
// `mesh` under p (on an edge, the first such triangle), or, for the default axis's side,
// whose polygon holds p: the paper's smallest-on-top pick. nullopt when p is in no
// triangle, or in none of the areas. O(triangles + areas).
std::optional<std::size_t> pick_area(const FlatMesh& mesh, const std::vector<FoldableArea>& areas, Vec2 p);

}  // namespace orchid

// Fold analysis of a paper cutout (sculpture paper sections 5, 6.2, 6.3, Figs. 8-11):
// where a sheet of paper of this shape would fold. It runs on the boundary-only
// constrained Delaunay triangulation of the flat outline, apart from the
// level-of-detail mesh (interior points would make every inner triangle a junction).
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "geometry/mesh.h"
#include "geometry/vec.h"

namespace orchid {

// Teddy's classes (Igarashi et al. 1999; the sculpture paper's Fig. 8): a terminal
// triangle has two edges on the silhouette, a sleeve one, a junction none. (The
// paper's text says "one, two or no" in that order; its Fig. 8 and Teddy agree on
// two, one, none, which is what is meant.)
enum class TriangleClass : std::uint8_t { Terminal, Sleeve, Junction };

struct FoldAxis {
  enum class Kind {
    JunctionTerminal,  // Fig. 11(b): between a junction and a terminal branch
    JunctionJunction,  // Fig. 11(c): the shortest edge between two junctions
    Narrowing,         // beyond the paper: a neck between facing concavities with no junction
    Default,           // Fig. 10: no concavity to fold about
    Crease,            // a user's fold line
  };
  Kind kind = Kind::Default;
  Vec2 from, to;                   // on the outline (for Default: through the head's nearest point)
  std::uint32_t a = 0, b = 0;      // ring indices of from and to (not for Default)
};
const char* axis_kind_name(FoldAxis::Kind kind);

// One side of an axis: what the axis and the silhouette walk from `from` to `to`
// (counter-clockwise) enclose. Stored as that stretch of the ring, not as a list of
// triangles or points, so that many nested areas cost O(1) each.
struct FoldableArea {
  int axis = 0;
  int parent = -1;                 // the smallest area that strictly contains this one
  double area = 0;
  std::size_t triangles = 0;       // of the boundary-only mesh inside it
  bool whole = false;              // the whole part (the default axis's one area)
  std::uint32_t ring_begin = 0, ring_end = 0;  // else: the ring vertices from begin round to end
  // A crease's piece starts and ends between ring vertices: its whole polygon.
  std::vector<Vec2> polygon;
};



// Whether ring vertex i lies in the stretch of the ring an area's silhouette walk takes.
bool area_holds_ring_vertex(const FoldableArea& area, std::uint32_t i, std::size_t ring_size);

struct FoldAnalysis {
  FlatMesh mesh;                         // the boundary-only triangulation of the ring
  std::vector<TriangleClass> classes;    // of every triangle, before pruning
  std::vector<char> pruned;              // per triangle: cut away as too small to fold
  std::vector<TriangleClass> reclassified;  // of every kept triangle, after pruning
  std::vector<FoldAxis> axes;
  std::vector<FoldableArea> areas;       // two per axis (one for Default: the whole part)
};

// The polygon of an area: its stretch of the ring closed by its axis (or a crease's).
std::vector<Vec2> area_perimeter(const FoldAnalysis& analysis, const FoldableArea& area);

// `ring` is a prepared outline (counter-clockwise, simple); `head` the flower head, for
// the default axis of Fig. 10.
FoldAnalysis analyze_folds(const std::vector<Vec2>& ring, Vec2 head);

// The smallest foldable area of the analysis whose perimeter contains p (the paper's
// smallest-on-top pick; creases' pieces are not picked), or -1 if p is in none.
int pick_area(const FoldAnalysis& analysis, Vec2 p);

}  // namespace orchid

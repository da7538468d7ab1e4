// Fold analysis of a paper cutout (sculpture paper sections 5, 6.2, 6.3, Figs. 8-11):
// where a sheet of paper of this shape would fold. It runs on the boundary-only
// constrained Delaunay triangulation of the flat outline, apart from the
// level-of-detail mesh (interior points would make every inner triangle a junction).
//
// The steps, each in a file of its own in src/cutout/:
//   triangle_dual     the triangles' dual graph (section 5)
//   teddy_pruning     Teddy's classes (Fig. 8) and the pruning of small branches (6.2, Fig. 9)
//   fold_chains       the runs of sleeves between junctions and terminals (6.2)
//   fold_axes         axes along the chains (6.2, Fig. 11 b, c) and necks, beyond the paper
//   fallback_axes     the complications of section 6.3 and the default axis of Fig. 10
//   foldable_areas    the sides of each axis, nested, and the pick under a point (Fig. 11 e)
#pragma once

#include <optional>
#include <vector>

#include "cutout/fallback_axes.h"
#include "cutout/fold_axes.h"
#include "cutout/foldable_areas.h"
#include "cutout/teddy_pruning.h"
#include "geometry/mesh.h"
#include "geometry/vec.h"

namespace orchid {

// The Teddy triangulation (mesh, classes, pruned, reclassified), with its axes and areas.
struct FoldAnalysis : TeddyTriangulation {
  std::vector<FoldAxis> axes;
  std::vector<FoldableArea> areas;  // two per axis (one for Default: its side away from the head)
};

// The polygon of an area: its stretch of the ring closed by its axis (or a crease's).
std::vector<Vec2> area_perimeter(const FoldAnalysis& analysis, const FoldableArea& area);

// `ring` is a prepared outline (counter-clockwise, simple); `head` the flower head, for
// the default axis of Fig. 10. The axes are, in this order: section 6.2's along the
// chains, then the necks; when there are none, section 6.3's from the junctions before
// pruning; when there are still none, the default axis alone, with the side of it toward
// the point farthest from the head as its one area (default_area).
FoldAnalysis analyze_folds(const std::vector<Vec2>& ring, Vec2 head);

// The index of the smallest foldable area of the analysis whose perimeter contains p
// (the paper's smallest-on-top pick; creases' pieces are not picked); nullopt if p is in
// none.
std::optional<std::size_t> pick_area(const FoldAnalysis& analysis, Vec2 p);

}  // namespace orchid

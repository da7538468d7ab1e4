// Fold analysis: the steps of fold_analysis.h, composed.
#include "cutout/fold_analysis.h"

#include <utility>

#include "cutout/fold_chains.h"
#include "cutout/triangle_dual.h"
#include "cgal/triangulate.h"

namespace orchid {

FoldAnalysis analyze_folds(const std::vector<Vec2>& ring, Vec2 head) {
  FlatMesh mesh = triangulate_ring(ring);
  const TriangleDual dual = triangle_dual(mesh);
  FoldAnalysis out{teddy_triangulation(std::move(mesh), dual), {}, {}};

  AxisList axes(ring);
  const std::vector<FoldChain> chains = fold_chains(out, dual);
  add_junction_axes(out, chains, axes);
  add_neck_axes(ring, chains, axes);
  if (axes.empty()) add_pre_pruning_junction_axes(out, axes);

  if (axes.empty()) {
    out.axes = {default_axis(ring, head)};
    out.areas = {default_area(out.mesh, out.axes[0], farthest_point(ring, head))};
  } else {
    out.axes = axes.axes();
    out.areas = foldable_areas(ring, out.axes);
  }
  return out;
}

std::vector<Vec2> area_perimeter(const FoldAnalysis& analysis, const FoldableArea& area) {
  return area_perimeter(analysis.mesh.vertices, area);
}

std::optional<std::size_t> pick_area(const FoldAnalysis& analysis, Vec2 p) {
  return pick_area(analysis.mesh, analysis.areas, p);
}

}  // namespace orchid

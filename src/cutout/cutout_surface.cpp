// Cutout surface: constrained Delaunay triangulation of the outline plus an interior
// lattice (sculpture paper 6.1, 6.6), with the part's hinges as edges (6.4, 9).
#include "cutout/cutout_surface.h"

#include <optional>

#include "cgal/triangulate.h"
#include "cutout/hinge_cut.h"
#include "cutout/lattice.h"

namespace orchid {

FlatMesh build_cutout_surface(const std::vector<Vec2>& ring, double spacing,
                              const std::vector<std::vector<Vec2>>& hinges) {
  const double clearance = 0.5 * spacing;
  if (!hinges.empty()) {
    const HingeCut cut = cut_hinges(ring, hinges, spacing);
    if (!cut.segments.empty() && !cut.too_many_crossings) {
      HingedSheet sheet;
      sheet.points = ring;
      sheet.points.insert(sheet.points.end(), cut.points.begin(), cut.points.end());
      const std::vector<Vec2> lattice = interior_lattice(ring, spacing, clearance, cut.pieces);
      sheet.points.insert(sheet.points.end(), lattice.begin(), lattice.end());
      sheet.ring_size = ring.size();
      sheet.outline = outline_loop(ring, cut);
      sheet.hinges = cut.segments;
      if (std::optional<FlatMesh> mesh = triangulate_with_hinges(sheet)) return std::move(*mesh);
      // Hinges the triangulation cannot take (they overlap along a stretch), or that cross
      // too often (base/budget.h): the sheet without them, as before hinges were edges.
    }
  }
  return triangulate_ring(ring, interior_lattice(ring, spacing, clearance));
}

}  // namespace orchid

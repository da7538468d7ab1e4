// Cutout surface: constrained Delaunay triangulation of the outline plus an interior
// lattice (sculpture paper 6.1, 6.6).
#include "cutout/cutout_surface.h"

#include "cutout/lattice.h"
#include "cgal/triangulate.h"

namespace orchid {

FlatMesh build_cutout_surface(const std::vector<Vec2>& ring, double spacing) {
  return triangulate_ring(ring, interior_lattice(ring, spacing, 0.5 * spacing));
}

}  // namespace orchid

// The part the sculpt stage works on: one component made into a surface, with its flat
// layout, the fold analysis the cutout made of it, the creases drawn across it, what
// each fold did, and where it points from the head. A flower (flower/flower.h) is a list
// of them.
#pragma once

#include <cstddef>
#include <string>
#include <vector>

#include "cutout/fold_analysis.h"
#include "document/component.h"
#include "geometry/mesh.h"
#include "geometry/vec.h"
#include "sculpt/crease.h"

namespace orchid {

// What a fold or crease did, for the analysis: which area, by how much, and the worst
// edge stretch that fold alone gives the sheet under each law (section 9).
struct FoldRecord {
  std::size_t operation = 0;  // its index among all the flower's operations
  bool crease = false;
  int area = 0;               // index into the part's fold_sites(part).areas
  double angle_degrees = 0;
  double stretch_linear = 0, stretch_isometric = 0;  // max |3D edge / flat edge - 1|
};

struct Part {
  std::string id;
  ComponentKind kind = ComponentKind::Cutout;
  SurfaceKind surface = SurfaceKind::Cutout;
  int layer = 0;
  Material material;
  FlatMesh flat;          // the flat layout in canvas coordinates, as cut
  FoldAnalysis analysis;  // where it would fold, on the boundary-only triangulation
  std::vector<Crease> creases;  // in the order of their operations
  Mesh3 mesh;             // the posed surface, in document units
  std::vector<FoldRecord> folds;
  // Where the part points from the head, and the line across it in the flower's face
  // (heading x view axis), both turned by its poses: a pitch tips it about `across`.
  // Zero for a part centred on the head.
  Vec3 heading, across;
};

// A part's fold axes and foldable areas as they are numbered for the analysis writers
// and FoldRecord::area: the analysis's, then each crease's axis and its two pieces, in
// the order the creases were made.
struct FoldSites {
  std::vector<FoldAxis> axes;
  std::vector<FoldableArea> areas;

  explicit FoldSites(const FoldAnalysis& analysis) : axes(analysis.axes), areas(analysis.areas) {}
  // Numbers the crease's axis next and its pieces after the areas, naming that axis.
  void add(const Crease& crease);
};

// The part's analysis and creases, numbered together.
FoldSites fold_sites(const Part& part);

}  // namespace orchid

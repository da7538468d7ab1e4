// The flower: every component of a document made into a surface and posed, with its
// material and layer. What the exporters write.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "cutout/fold_analysis.h"
#include "document/document.h"
#include "base/problems.h"
#include "geometry/mesh.h"

namespace orchid {

// What a fold or crease did, for the analysis: which area, by how much, and the worst
// edge stretch that fold alone gives the sheet under each law (section 9).
struct FoldRecord {
  std::size_t operation = 0;  // its index among all the flower's operations
  bool crease = false;
  int area = -1;              // index into the part's analysis.areas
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
  Mesh3 mesh;             // the posed surface, in document units
  std::vector<FoldRecord> folds;
  // Where the part points from the head, and the line across it in the flower's face
  // (heading x view axis), both turned by its poses: a pitch tips it about `across`.
  // Zero for a part centred on the head.
  Vec3 heading, across;
};

struct Flower {
  std::string name;
  Units units = Units::Millimetres;
  Vec2 head;
  std::vector<Part> parts;
};

// Distance between neighbouring onion-skin layers, so that overlapping flat parts do
// not z-fight: 0.2 mm, whatever the document's units.
constexpr double kLayerGapMetres = 0.0002;

// The most parts a flower has, its copies (mirror, arrange) included: as many as a
// document may have components (ReadLimits::max_components).
constexpr std::size_t kMaxParts = 256;

struct BuildLimits {
  double max_outline_points = 2e6;   // after resampling to the spacing
  double max_surface_points = 4e6;   // interior lattice points of one component
  // Work out each fold's stretch under both laws (FoldRecord), which costs two refolds
  // of the part per fold: only the analysis shows it.
  bool fold_stretch = true;
};

// Builds every component and applies the operations: the document's, then `extra` (the
// --ops files'), folds of child areas before their parents'. Problems (an outline that
// cannot be paper, a detail so fine the mesh would be absurd, an operation on no
// component or outside it) are placed where they stand; nullopt if any.
std::optional<Flower> build_flower(const Document& doc, Problems& problems, BuildLimits limits = {},
                                   const std::vector<Operation>& extra = {});

}  // namespace orchid

// The flower: every component of a document made into a part (sculpt/part.h: its
// surface, posed, with its material and layer). What the exporters write.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "base/budget.h"
#include "base/problems.h"
#include "document/document.h"
#include "geometry/vec.h"
#include "sculpt/part.h"

namespace orchid {

struct Flower {
  std::string name;
  Units units = Units::Millimetres;
  Vec2 head;
  std::vector<Part> parts;
};

struct BuildLimits {
  double max_outline_points = budget::kPartOutlinePoints;  // of one part, after resampling to the spacing
  double max_surface_points = budget::kPartSurfacePoints;  // interior lattice points of one part
  // The whole command's (flower/work_budget.h), checked before any part is built.
  double max_points = budget::kCommandPoints;
  double max_triangles = budget::kCommandTriangles;
  std::size_t max_operations = budget::kCommandOperations;
  // Work out each fold's stretch under both laws (FoldRecord), which costs two refolds
  // of the part per fold: only the analysis shows it.
  bool fold_stretch = true;
};

// Builds every component and applies the operations: the document's, then `extra` (the
// --ops files'), folds of child areas before their parents'. Problems (an outline that
// cannot be paper, a detail so fine the mesh would be absurd, an operation on no
// component or outside it) are placed where they stand; nullopt if any. A flower has at
// most kMaxParts parts (flower/part_names.h), its copies included; each lies on its
// own plane (flower/layers.h).
std::optional<Flower> build_flower(const Document& doc, Problems& problems, BuildLimits limits = {},
                                   const std::vector<Operation>& extra = {});

}  // namespace orchid

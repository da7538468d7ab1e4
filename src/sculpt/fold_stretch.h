// The stretch figures of sculpture paper section 9: how much a fold stretches the
// sheet's edges (Eq. 1's linear law stretches it beyond 90 degrees; the isometric law
// keeps lengths across the axis). Only the analysis shows them.
#pragma once

#include <vector>

#include "geometry/mesh.h"
#include "geometry/vec.h"
#include "sculpt/fold.h"

namespace orchid {

// The worst |3D edge / flat edge - 1| over the edges of `flat`'s triangles, the 3D
// edges between `positions` (one per vertex of `flat`).
double worst_stretch(const FlatMesh& flat, const std::vector<Vec3>& positions);

struct FoldStretch {
  double linear = 0, isometric = 0;
};

// The worst stretch `fold` alone gives the sheet under each law: the vertices marked
// `moving` folded from `unfolded`, the flat layout laid at the fold's plane.
FoldStretch fold_stretch(const FoldSpec& fold, const FlatMesh& flat, const std::vector<char>& moving,
                         const std::vector<Vec3>& unfolded);

}  // namespace orchid

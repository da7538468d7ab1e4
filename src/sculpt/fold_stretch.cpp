// Edge stretch of a folded sheet, under each fold law (sculpture paper section 9).
#include "sculpt/fold_stretch.h"

#include <algorithm>
#include <cmath>

namespace orchid {

double worst_stretch(const FlatMesh& flat, const std::vector<Vec3>& positions) {
  double worst = 0;
  for (const Triangle& t : flat.triangles)
    for (int k = 0; k < 3; ++k) {
      const std::uint32_t a = t[k], b = t[(k + 1) % 3];
      const double flat_len = distance(flat.vertices[a], flat.vertices[b]);
      if (flat_len > 0) worst = std::max(worst, std::fabs(length(positions[b] - positions[a]) / flat_len - 1));
    }
  return worst;
}

FoldStretch fold_stretch(const FoldSpec& fold, const FlatMesh& flat, const std::vector<char>& moving,
                         const std::vector<Vec3>& unfolded) {
  FoldStretch stretch;
  for (FoldLaw law : {FoldLaw::Linear, FoldLaw::Isometric}) {
    FoldSpec alone = fold;
    alone.law = law;
    std::vector<Vec3> once = unfolded;
    apply_fold(alone, flat.vertices, moving, once, &flat.vertices);
    (law == FoldLaw::Linear ? stretch.linear : stretch.isometric) = worst_stretch(flat, once);
  }
  return stretch;
}

}  // namespace orchid

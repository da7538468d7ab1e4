// A part's fold axes and areas, its analysis's and its creases', numbered together.
#include "sculpt/part.h"

namespace orchid {

void FoldSites::add(const Crease& crease) {
  axes.push_back(crease.axis);
  for (FoldableArea piece : crease.pieces) {
    piece.axis = static_cast<int>(axes.size() - 1);
    areas.push_back(std::move(piece));
  }
}

FoldSites fold_sites(const Part& part) {
  FoldSites sites(part.analysis);
  for (const Crease& crease : part.creases) sites.add(crease);
  return sites;
}

}  // namespace orchid

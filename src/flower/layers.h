// The planes a flower's parts lie on: onion-skin layers (sculpture paper section 8.2),
// and within a layer one plane per part, so that overlapping flat parts never z-fight.
#pragma once

#include <vector>

#include "flower/part_names.h"

namespace orchid {

// Distance between neighbouring onion-skin layers, so that overlapping flat parts do
// not z-fight: 0.2 mm, whatever the document's units.
constexpr double kLayerGapMetres = 0.0002;

// Each part's plane, in document units of `metres_per_unit` metres, in the order of
// `names`: its layer's, and within a layer the parts in the order they appear, a
// fraction of the gap apart, so that no two flat parts share a plane.
std::vector<double> plane_heights(const PartNames& names, double metres_per_unit);

}  // namespace orchid

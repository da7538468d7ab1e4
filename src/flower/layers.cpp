// Onion-skin planes for a flower's parts (sculpture paper section 8.2).
#include "flower/layers.h"

#include <cstddef>
#include <map>

namespace orchid {

std::vector<double> plane_heights(const PartNames& names, double metres_per_unit) {
  std::map<int, std::size_t> count, seen;
  for (const auto& part : names.parts) ++count[part.second.layer];
  std::vector<double> z;
  for (const auto& part : names.parts) {
    const int layer = part.second.layer;
    const double rank = static_cast<double>(seen[layer]++) / static_cast<double>(count[layer]);
    z.push_back((layer + rank) * kLayerGapMetres / metres_per_unit);
  }
  return z;
}

}  // namespace orchid

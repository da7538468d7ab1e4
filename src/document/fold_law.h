// The laws a fold turns the sheet by (sculpture paper sections 6.4 and 9).
#pragma once

namespace orchid {

enum class FoldLaw {
  Linear,     // Eq. 1 of the sculpture paper: each vertex turns by angle * d / dmax
  Isometric,  // a cylindrical bend with the same angles, keeping lengths along the sheet
};

}  // namespace orchid

// Where a built part points from the head, for the poses (sculpture paper section 8.3):
// its heading, and the line across it in the flower's face about which a pitch tips it.
#pragma once

#include "document/component.h"
#include "geometry/vec.h"
#include "sculpt/part.h"

namespace orchid {

// A part within this share of its reach of the head from it points nowhere.
constexpr double kCentred = 0.02;

// Sets Part::heading and Part::across: a three-stroke part along its axis stroke, any
// other from the head toward the mean of its vertices (none when that is within kCentred
// of its reach of the head: a disc on the head points nowhere, whatever its lattice's
// rounding says). The line across it in the flower's face (heading x view axis, so that
// a positive pitch lifts it toward the viewer) goes with it. Both stay zero when the
// part points nowhere.
void set_heading(Part& part, const Component& c, Vec2 head);

}  // namespace orchid

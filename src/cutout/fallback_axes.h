// Section 6.3 of the sculpture paper: what an outline is folded about when the chains
// of its pruned triangulation give no axis (fold_axes.h), in the paper's two
// complications. Readings of the paper are marked "Reading:".
#pragma once

#include <vector>

#include "cutout/fold_axes.h"
#include "cutout/teddy_pruning.h"
#include "geometry/vec.h"

namespace orchid {

// The first complication: pruning removed every junction, though the outline has
// concavities. "There is usually at least one pre-pruning junction triangle that is
// larger and shaped closer to an equilateral. The shortest edge of this triangle is the
// significant fold axis." Reading, and beyond it: the shortest edge can cut off a
// corner that pruning rightly removed (the mitten's), so among the edges of the eight
// largest, most equilateral junctions before pruning (16), those added (as
// junction-terminal axes) are the edges whose smaller side stands out farthest beyond
// its semicircle, the best first and one for each lobe of the ring (a U gets one for each
// arm); none that stands out means no axis here. A lobe is the widest such side holding
// the edge's own (chords across one lobe at different heights fold it once), and lobes
// within two of the ring's points of each other (two spacings) touch: of touching lobes
// only the smaller folds, an appendage onto the body it meets at their notch (the
// mitten's thumb, not its palm's top, whichever chord jitter made stand out more). Nothing is added when the triangulation had no junction
// before pruning, or when the outline is nearly convex (its area 95% of its convex
// hull's or more): that has no concavity to fold about.
void add_pre_pruning_junction_axes(const TeddyTriangulation& teddy, AxisList& axes);

// The second complication, and Fig. 10: no axis at all. Reading: "the line orthogonal
// to the vector that extends from the origin to the point on the surface that is
// furthest from the origin", the origin being the flower head `head`; it is drawn
// through the outline's point nearest the head, where the part is anchored (through the
// head itself when the head is inside the part, which is then pinned there), as far as
// the part reaches across either side of it.
// Its area is the side toward the ring's point farthest from the head (farthest_point),
// foldable_areas.h's default_area.
FoldAxis default_axis(const std::vector<Vec2>& ring, Vec2 head);

// The ring vertex farthest from `head` (the first of equals): "the point on the surface
// that is furthest from the origin".
Vec2 farthest_point(const std::vector<Vec2>& ring, Vec2 head);

}  // namespace orchid

// The chordal axis of an outline (Teddy, Igarashi et al. 1999), about which the column
// is inflated: drawn on the pruned Teddy triangulation, the same one the fold analysis
// finds its axes on (cutout/teddy_pruning.h, walked through its dual), which is why the
// column depends on that and on nothing else of the cutout's fold analysis.
#pragma once

#include <vector>

#include "cutout/teddy_pruning.h"
#include "geometry/segment_grid.h"

namespace orchid {

// The chordal axis of `teddy`'s boundary-only triangulation (its vertices the ring), as
// segments, triangle by triangle in order. An edge is internal when it is not an edge of
// the ring (ring edges join ring vertices i and i + 1 mod n) and the triangle across it
// was kept by Teddy's pruning (sculpture paper section 6.2, Fig. 9). A sleeve (two
// internal edges) adds the segment joining their midpoints, a junction (three) the
// segments from its centroid to theirs, a terminal (one) nothing: its edge's midpoint
// already ends a neighbour's segment. A kept triangle with no internal edge (the ring
// is one triangle, or pruning took every branch around it) is a one-point axis at its
// centroid; with only two terminals back to back (a ring of four vertices), the axis is
// the midpoint of their shared edge. Empty when there are no triangles.
std::vector<Segment> chordal_axis(const TeddyTriangulation& teddy);

}  // namespace orchid

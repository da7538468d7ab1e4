// A crease (sculpture paper sections 5 and 9, the user study's first request): a straight
// line or a polyline (a curved crease: "creasing doesn't have to be restricted to a
// straight line") drawn across a part, about which the piece on one side turns as a hinge. A value made
// from the part's ring and the operation; the part keeps its creases beside its fold
// analysis (sculpt/part.h), which stays as the cutout made it.
#pragma once

#include <array>
#include <cstddef>
#include <optional>
#include <vector>

#include "base/problems.h"
#include "cutout/fold_analysis.h"
#include "document/operation.h"
#include "geometry/vec.h"

namespace orchid {

struct Crease {
  FoldAxis axis;  // Kind::Crease, from and to where the line crosses the outline
  // The line clipped to the part: from the first crossing to the second in the line's
  // order, the line's points between, crossings included (2 points for a straight crease).
  std::vector<Vec2> hinge;
  // The two pieces the line cuts the outline into, each its polygon (from one crossing
  // round the ring to the other, closed by the clipped line) and the ring vertices between.
  // Their `axis` is set where they join a part's numbering (FoldSites::add).
  std::array<FoldableArea, 2> pieces;
  std::size_t lifted = 0;  // the piece holding the operation's "side"
};

// The crease `op` asks of a part whose outline is `ring` (counter-clockwise, simple):
// its line (a polyline that never crosses itself) must cross the outline twice, inside
// the part between, cutting off some of it on either side, and its "side" must lie
// inside the outline, off the line. nullopt otherwise, the problem placed at the line or
// the side, with the reason.
std::optional<Crease> make_crease(const Operation& op, const CreaseOp& crease, const std::vector<Vec2>& ring,
                                  Problems& problems);

// The crease's hinge as a polyline on the canvas: the clipped line from the first crossing
// of the outline to the second, in order, crossings included (Crease::hinge). What the
// level-of-detail mesh keeps as its edges and the analysis draws.
std::vector<Vec2> crease_hinge(const Crease& crease);

// Whether the crease is curved: its hinge bends (more than 2 points).
inline bool is_curved(const Crease& crease) { return crease.hinge.size() > 2; }

}  // namespace orchid

// A crease (sculpture paper section 9, the user study's first request): a straight line
// drawn across a part, about which the piece on one side turns as a hinge. A value made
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
  // The two pieces the line cuts the outline into, each its polygon (from one crossing
  // round the ring to the other, closed by the crease) and the ring vertices between.
  // Their `axis` is set where they join a part's numbering (FoldSites::add).
  std::array<FoldableArea, 2> pieces;
  std::size_t lifted = 0;  // the piece holding the operation's "side"
};

// The crease `op` asks of a part whose outline is `ring` (counter-clockwise, simple):
// its line must cross the outline twice, inside the part between, cutting off some of
// it on either side, and its "side" must lie inside the outline, off the line. nullopt
// otherwise, the problem placed at the line or the side.
std::optional<Crease> make_crease(const Operation& op, const CreaseOp& crease, const std::vector<Vec2>& ring,
                                  Problems& problems);

// The line the crease's lifted piece turns about, as a polyline from where it enters the
// outline to where it leaves (its segment of the line today): the hinge that the part's
// level-of-detail mesh takes as edges (cutout/cutout_surface.h).
std::vector<Vec2> crease_hinge(const Crease& crease);

}  // namespace orchid

// Arranging a sketched sepal and petal round the head (sculpture paper section 8: the
// flower's three sepals and two petals, in bilateral symmetry): the dorsal sepal points
// up, the lateral sepals stand their angle from it on either side, the right one the
// mirror of the left, and the petal and its mirror stand theirs.
#pragma once

#include <optional>

#include "base/problems.h"
#include "document/operation.h"
#include "geometry/vec.h"
#include "sculpt/part.h"

namespace orchid {

// The copies an arrange makes, still under their originals' ids and on their planes.
struct Arrangement {
  Part left_sepal, right_sepal, mirrored_petal;
};

// Turns `sepal` to point up from `head` and `petal` to its angle on the side it was
// drawn, and makes the copies. nullopt, the problem placed at the operation, when either
// part is centred on the head (then `sepal` may have turned already).
std::optional<Arrangement> arrange_parts(const Operation& op, const ArrangeOp& arrange, Part& sepal, Part& petal,
                                         Vec2 head, Problems& problems);

}  // namespace orchid

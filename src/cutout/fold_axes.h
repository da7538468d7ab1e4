// Fold axes along the chains of the pruned Teddy triangulation: the two criteria of
// the sculpture paper's section 6.2 (Fig. 11 b, c), and necks, beyond the paper. The
// fall-backs of section 6.3, for outlines these give no axis, are in fallback_axes.h.
#pragma once

#include <cstdint>
#include <utility>
#include <vector>

#include "cutout/fold_chains.h"
#include "cutout/teddy_pruning.h"
#include "geometry/vec.h"

namespace orchid {

struct FoldAxis {
  enum class Kind {
    JunctionTerminal,  // Fig. 11(b): between a junction and a terminal branch
    JunctionJunction,  // Fig. 11(c): the shortest edge between two junctions
    Narrowing,         // beyond the paper: a neck between facing concavities with no junction
    Default,           // Fig. 10: no concavity to fold about
    Crease,            // a user's fold line
  };
  Kind kind = Kind::Default;
  Vec2 from, to;               // on the outline (for Default: through the head's nearest point)
  std::uint32_t a = 0, b = 0;  // ring indices of from and to (not for Default)
};
const char* axis_kind_name(FoldAxis::Kind kind);

// The axes found so far, in the order found. Axes whose ends are both within 2.5 mean
// ring edges of another's are the same fold (a tie in a corridor of even width): the
// first one found is kept, and a later one is not added.
class AxisList {
 public:
  explicit AxisList(const std::vector<Vec2>& ring);
  // The axis of this kind along the chord from ring vertex `edge.first` to `edge.second`,
  // unless it is the same fold as one already listed.
  void add(FoldAxis::Kind kind, std::pair<std::uint32_t, std::uint32_t> edge);
  bool empty() const { return axes_.empty(); }
  const std::vector<FoldAxis>& axes() const { return axes_; }

 private:
  const std::vector<Vec2>& ring_;
  double mean_edge_ = 0;
  std::vector<FoldAxis> axes_;
};

// Section 6.2's axes, chain by chain (fold_chains.h): where a junction's chain ends at a
// terminal, its first edge (Fig. 11 b); where it ends at another junction further on in
// triangle order, across a corridor (more than one edge), the corridor's shortest edge,
// the first of equals (Fig. 11 c).
void add_junction_axes(const TeddyTriangulation& teddy, const std::vector<FoldChain>& chains, AxisList& axes);

// Beyond the paper (its section 6.3 leaves S and U shapes, peanuts and hourglasses
// without an axis): along every chain, a width that is a local minimum, with the sheet
// at least 1.5 times wider somewhere on both sides, is a neck; in each basin between two
// wide places only the narrowest counts. O(chain length) each.
void add_neck_axes(const std::vector<Vec2>& ring, const std::vector<FoldChain>& chains, AxisList& axes);

}  // namespace orchid

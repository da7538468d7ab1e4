// Hinge lines cut to a cutout (sculpture paper sections 6.4 and 9): the fold axes and
// creases a part's operations turn about, clipped to its outline, cut where they meet
// the outline and one another, and divided at about the mesh spacing, ready to be
// constrained edges of its level-of-detail triangulation (cutout/cutout_surface.h), so
// that a hinge is a row of mesh edges and the sheet either side turns about it unstretched.
#pragma once

#include <array>
#include <cstdint>
#include <vector>

#include "base/budget.h"
#include "geometry/segment_grid.h"
#include "geometry/vec.h"

namespace orchid {

// The new points sit after the ring's n: point k of `points` is vertex n + k.
struct HingeCut {
  static constexpr std::uint32_t kInside = UINT32_MAX;
  std::vector<Vec2> points;                           // where hinges meet ring edges, and along them
  std::vector<std::uint32_t> on_edge;                 // per point: the ring edge it lies on, or kInside
  std::vector<std::array<std::uint32_t, 2>> segments;  // the hinges' edges, vertex indices (ring or n + k)
  std::vector<Segment> pieces;                        // the hinges' stretches inside the part, undivided
  // More than `max_crossings` crossings of hinges with one another: the cut stopped
  // there, and the part is meshed without hinges (cutout/cutout_surface.h).
  bool too_many_crossings = false;
};

// `ring` is a prepared outline (counter-clockwise, simple) whose edges are about `spacing`
// long; each hinge a polyline (two points for a straight axis or crease) that may end on,
// inside or beyond the outline. Its stretches inside the outline are kept: where a hinge
// meets the outline within a millionth of a spacing of a ring vertex it uses that
// vertex (ring vertices keep their numbers: the fold analysis counts in them), elsewhere
// a new point on that ring edge (`on_edge`), kept out of the ring's numbering. Stretches
// are cut where hinges cross or touch, then divided into equal steps of about `spacing`.
// Stretches along a ring edge are left out (the outline is an edge there already).
// O(ring size x (hinge segments + stretches)) plus O(stretches^2) for the crossings.
HingeCut cut_hinges(const std::vector<Vec2>& ring, const std::vector<std::vector<Vec2>>& hinges, double spacing,
                    std::size_t max_crossings = budget::kPartHingeCrossings);

// The outline as a loop of vertex indices: the ring's in order, each edge's new points of
// `cut` spliced in along it.
std::vector<std::uint32_t> outline_loop(const std::vector<Vec2>& ring, const HingeCut& cut);

}  // namespace orchid

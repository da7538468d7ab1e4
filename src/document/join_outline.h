// An outline drawn in several open strokes (DESIGN.md section 3: "an outline may also be
// a list of open strokes that join end to end"), joined into one closed stroke: pieces
// in any order and direction, end gaps up to a stated tolerance closed.
#pragma once

#include <cstddef>
#include <string>
#include <vector>

#include "document/stroke.h"

namespace orchid {

struct JoinProblem {
  std::size_t offset = 0;  // in the source: the stroke (or point) where joining failed
  std::string message;     // "the end of stroke 2 is 3.1 mm from any other stroke's end (at most 0.5 mm is closed)"
};

// Joins `pieces` into one closed stroke (the closing point not repeated), keeping each
// point's source offset (a joint cut at an overshoot takes its segment's first point's).
// Ends within the tolerance whose last segments cross are cut at the crossing, so an
// overshoot at a joint joins like a gap. Returns false with `problem` set when the pieces do not form
// one closed loop.
bool join_outline(const std::vector<Stroke>& pieces, Stroke& out, JoinProblem& problem);

// The largest end gap join_outline closes for pieces whose joined outline has the
// bounding-box diagonal `diagonal` (document units): stated in the README and schema.
double outline_join_tolerance(double diagonal);

}  // namespace orchid

// The bytes of every input file of one command together, against the command's budget
// (DESIGN.md section 5, base/budget.h kCommandBytes), checked by their sizes before any
// is read. Every reader added later (textures, SVG, gallery items) counts its files here.
#pragma once

#include <cstddef>
#include <string>
#include <vector>

#include "base/problems.h"

namespace orchid {

// Whether the regular files among `paths` (in the order the command reads them) come
// to at most `budget` bytes together. Otherwise a BadInput problem at the file that
// crosses it, with the total so far and the budget. What cannot be looked at is left
// to its reader to report (load_source).
bool inputs_within_budget(const std::vector<std::string>& paths, std::size_t budget, Problems& problems);

}  // namespace orchid

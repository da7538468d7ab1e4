// What every document-reading fuzz target does with what it read, under the same
// budgets: a document is built (with the build's points held low, so that each run is
// short), and every problem is formatted. The limits themselves are tested elsewhere.
#pragma once

#include <optional>

#include "document/document.h"
#include "document/read_limits.h"
#include "flower/flower.h"

namespace orchid::fuzz {

inline ReadLimits read_limits() {
  ReadLimits limits;
  limits.max_stroke_points = 20000;
  limits.max_drawing_points = 40000;
  return limits;
}

inline void build_and_report(const std::optional<Document>& doc, Problems& problems) {
  if (doc) {
    BuildLimits build;
    build.max_outline_points = 2e4;
    build.max_surface_points = 2e4;
    build_flower(*doc, problems, build);
  }
  for (const Problem& p : problems.list()) (void)format_problem(p);
}

}  // namespace orchid::fuzz

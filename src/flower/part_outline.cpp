// Preparing a component's outline, its problems placed where the user drew them.
#include "flower/part_outline.h"

#include <variant>

#include "flower/part_limits.h"

namespace orchid {

std::optional<PreparedOutline> part_outline(const Document& doc, const Component& c, const BuildLimits& limits,
                                            Problems& problems) {
  if (c.outline.points.size() < 3) {
    doc.problem(problems, c.outline.offset, c.id, "an outline needs at least 3 distinct points");
    return std::nullopt;
  }
  const std::optional<double> spacing = limited_spacing(doc, c, limits, problems);
  if (!spacing) return std::nullopt;
  auto prepared = prepare_outline(c.outline.points, *spacing);
  if (auto* problem = std::get_if<OutlineProblem>(&prepared)) {
    const std::size_t at = problem->point < c.outline.point_offsets.size() ? c.outline.point_offsets[problem->point]
                                                                            : c.outline.offset;
    doc.problem(problems, problem->kind == OutlineProblem::Kind::SelfCrossing ? at : c.outline.offset, c.id,
                problem->message);
    return std::nullopt;
  }
  return std::get<PreparedOutline>(std::move(prepared));
}

}  // namespace orchid

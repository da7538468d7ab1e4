// Preparing a component's outline, its problems placed where the user drew them.
#include "flower/part_outline.h"

#include <cstdio>
#include <string>
#include <variant>

#include "flower/part_limits.h"

namespace orchid {
namespace {

// A self-crossing of an outline joined from several strokes, named in the user's strokes
// (the joined outline's point numbers are of a polygon they never drew).
std::string joined_crossing(const Stroke& outline, const OutlineProblem& problem) {
  const auto name = [&](std::size_t i) {
    return "point " + std::to_string(outline.joined_point[i]) + " of stroke " +
           std::to_string(outline.joined_stroke[i] + 1);
  };
  char where[96];
  std::snprintf(where, sizeof where, "(%.6g, %.6g)", problem.where.x, problem.where.y);
  return std::string("the outline crosses itself at ") + where + ": the edge from " + name(problem.point) +
         " meets the edge from " + name(problem.other_point) + " (strokes count from 1, their points from 0)";
}

}  // namespace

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
    const std::size_t at =
        problem->point < c.outline.point_offsets.size() ? c.outline.point_offsets[problem->point] : c.outline.offset;
    const bool crossing = problem->kind == OutlineProblem::Kind::SelfCrossing;
    const bool joined = c.outline.joined_stroke.size() == c.outline.points.size() &&
                        problem->point < c.outline.points.size() && problem->other_point < c.outline.points.size();
    doc.problem(problems, crossing ? at : c.outline.offset, c.id,
                crossing && joined ? joined_crossing(c.outline, *problem) : problem->message);
    return std::nullopt;
  }
  return std::get<PreparedOutline>(std::move(prepared));
}

}  // namespace orchid

// What each fold or crease folds, before the mesh exists. See fold_targets.h.
#include "sculpt/fold_targets.h"

#include <algorithm>
#include <cstdio>
#include <string>
#include <variant>

#include "base/quote.h"
#include "geometry/polyline.h"

namespace orchid {
namespace {

// The area a fold picks: the smallest foldable area of the analysis under its "at".
std::optional<int> picked_area(const Operation& op, const FoldOp& fold, const Part& part, Problems& problems) {
  if (!point_in_ring(part.analysis.mesh.vertices, fold.at)) {
    char where[96];
    std::snprintf(where, sizeof where, "(%.6g, %.6g)", fold.at.x, fold.at.y);
    op.problem(problems, fold.at_offset,
               std::string("\"at\" ") + where + " is outside the outline of " + quoted_input(part.id));
    return std::nullopt;
  }
  const std::optional<std::size_t> area = pick_area(part.analysis, fold.at);
  if (!area && part.analysis.areas.size() == 1 && part.analysis.areas[0].side != 0) {
    // DESIGN.md section 3: the default axis folds the side away from the head; the other stays.
    const FoldAxis& axis = part.analysis.axes[0];
    char what[256];
    std::snprintf(what, sizeof what,
                  "\"at\" (%.6g, %.6g) is on the side of the default fold axis that stays (the side toward the "
                  "point farthest from the head folds): pick a point on the other side of the axis from (%.6g, %.6g) to (%.6g, %.6g)",
                  fold.at.x, fold.at.y, axis.from.x, axis.from.y, axis.to.x, axis.to.y);
    op.problem(problems, fold.at_offset, what);
    return std::nullopt;
  }
  if (!area) {
    op.problem(problems, fold.at_offset, "no foldable area holds \"at\" (it is on an axis)");
    return std::nullopt;
  }
  return static_cast<int>(*area);
}

}  // namespace

bool FoldTargets::all_found() const {
  return std::all_of(areas.begin(), areas.end(), [](const std::optional<int>& a) { return a.has_value(); });
}

FoldTargets pick_fold_targets(const std::vector<ShapingOp>& ops, const Part& part) {
  FoldTargets targets(part.analysis);
  for (const ShapingOp& shaping : ops) {
    const Operation& op = *shaping.op;
    Problems& problems = targets.problems.emplace_back();
    std::optional<int>& area = targets.areas.emplace_back();
    if (const FoldOp* fold = std::get_if<FoldOp>(&op.action)) {
      area = picked_area(op, *fold, part, problems);
    } else if (const CreaseOp* line = std::get_if<CreaseOp>(&op.action)) {
      if (auto crease = make_crease(op, *line, part.analysis.mesh.vertices, problems)) {
        targets.sites.add(*crease);
        area = static_cast<int>(targets.sites.areas.size() - crease->pieces.size() + crease->lifted);
        targets.creases.push_back(std::move(*crease));
      }
    }
  }
  return targets;
}

std::vector<std::vector<Vec2>> hinge_lines(const FoldTargets& targets) {
  std::vector<char> used(targets.sites.axes.size(), 0);
  for (const std::optional<int>& area : targets.areas)
    if (area) used[static_cast<std::size_t>(targets.sites.areas[static_cast<std::size_t>(*area)].axis)] = 1;
  std::vector<std::vector<Vec2>> lines;
  for (std::size_t axis = 0; axis < used.size(); ++axis) {
    if (!used[axis]) continue;
    if (axis < targets.analysis_axes)
      lines.push_back({targets.sites.axes[axis].from, targets.sites.axes[axis].to});
    else
      lines.push_back(crease_hinge(targets.creases[axis - targets.analysis_axes]));
    // The same line twice (a side creased twice, either way round) is one hinge: as two
    // overlapping constraints the triangulation would refuse them both.
    std::vector<Vec2> reversed(lines.back().rbegin(), lines.back().rend());
    if (std::find_if(lines.begin(), lines.end() - 1, [&](const std::vector<Vec2>& l) {
          return l == lines.back() || l == reversed;
        }) != lines.end() - 1)
      lines.pop_back();
  }
  return lines;
}

}  // namespace orchid

// Joining an outline drawn in several open strokes: half the participants of the
// sculpture paper's study (section 8) drew an outline in more than one stroke. Each
// stroke end is paired with the one other end within the tolerance; the pairs must
// chain every stroke into one loop, walked from the first stroke in its drawn direction.
#include "document/join_outline.h"

#include <cmath>
#include <cstddef>
#include <string>
#include <vector>

#include "base/problems.h"
#include "document/format_limits.h"
#include "geometry/vec.h"

namespace orchid {
namespace {

// Ends are numbered 2 * stroke (its first point) and 2 * stroke + 1 (its last).
constexpr std::size_t kNoEnd = static_cast<std::size_t>(-1);

std::string stroke_name(std::size_t i) { return "stroke " + std::to_string(i + 1); }
std::string end_name(std::size_t end) {
  return std::string(end % 2 ? "the last point of " : "the first point of ") + stroke_name(end / 2);
}

Vec2 end_point(const std::vector<Stroke>& pieces, std::size_t end) {
  const Stroke& s = pieces[end / 2];
  return end % 2 ? s.points.back() : s.points.front();
}

std::size_t point_offset(const Stroke& s, std::size_t i) {
  return i < s.point_offsets.size() ? s.point_offsets[i] : s.offset;
}

std::size_t end_offset(const std::vector<Stroke>& pieces, std::size_t end) {
  const Stroke& s = pieces[end / 2];
  return point_offset(s, end % 2 ? s.points.size() - 1 : 0);
}

bool fail(JoinProblem& problem, std::size_t offset, std::string message) {
  problem.offset = offset;
  problem.message = std::move(message);
  return false;
}

// Every stroke has two points at least, and there are 1 to kMaxOutlineStrokes of them.
bool check_counts(const std::vector<Stroke>& pieces, JoinProblem& problem) {
  if (pieces.empty()) return fail(problem, 0, "an outline needs at least one stroke");
  if (pieces.size() > format::kMaxOutlineStrokes)
    return fail(problem, pieces[format::kMaxOutlineStrokes].offset,
                "an outline is drawn in at most " + std::to_string(format::kMaxOutlineStrokes) + " strokes, not " +
                    std::to_string(pieces.size()));
  for (std::size_t i = 0; i < pieces.size(); ++i)
    if (pieces[i].points.size() < 2)
      return fail(problem, pieces[i].offset,
                  stroke_name(i) + " of the outline has " + std::to_string(pieces[i].points.size()) +
                      (pieces[i].points.size() == 1 ? " point" : " points") +
                      "; a stroke that joins others needs at least 2");
  return true;
}

// The one end within `tolerance` of each end (its own stroke's other end included: a
// stroke that closes by itself), or a problem at the first end with none or several.
bool pair_ends(const std::vector<Stroke>& pieces, double tolerance, std::vector<std::size_t>& partner,
               JoinProblem& problem) {
  const std::size_t ends = 2 * pieces.size();
  partner.assign(ends, kNoEnd);
  for (std::size_t e = 0; e < ends; ++e) {
    std::vector<std::size_t> near;
    double nearest = INFINITY;
    for (std::size_t f = 0; f < ends; ++f) {
      if (f == e) continue;
      const double d = distance(end_point(pieces, e), end_point(pieces, f));
      nearest = std::fmin(nearest, d);
      if (d <= tolerance) near.push_back(f);
    }
    if (near.empty() && pieces.size() == 1)
      return fail(problem, end_offset(pieces, 1),
                  "the outline's one stroke is open: its ends are " + message_number(nearest) + " apart (gaps up to " +
                      message_number(tolerance) + " are closed)");
    if (near.empty())
      return fail(problem, end_offset(pieces, e),
                  end_name(e) + " of the outline is " + message_number(nearest) +
                      " from every other stroke end (gaps up to " + message_number(tolerance) +
                      " are closed): the outline is open there");
    if (near.size() > 1) {
      std::string names = end_name(near[0]);
      for (std::size_t k = 1; k < near.size(); ++k)
        names += (k + 1 == near.size() ? " and " : ", ") + end_name(near[k]);
      return fail(problem, end_offset(pieces, e),
                  end_name(e) + " of the outline meets " + names + " (within " + message_number(tolerance) +
                      "): an outline's strokes join end to end, two ends at each joint, not in a branch");
    }
    partner[e] = near[0];
  }
  return true;
}

// Appends a stroke's points to `out`, backward or as drawn; a first point on the last
// one appended (a joint drawn exactly) is left out.
void append_stroke(const Stroke& s, bool backward, double same, Stroke& out) {
  const std::size_t n = s.points.size();
  for (std::size_t k = 0; k < n; ++k) {
    const std::size_t i = backward ? n - 1 - k : k;
    if (k == 0 && !out.points.empty() && distance(out.points.back(), s.points[i]) <= same) continue;
    out.points.push_back(s.points[i]);
    out.point_offsets.push_back(point_offset(s, i));
  }
}

}  // namespace

double outline_join_tolerance(double diagonal) { return format::kOutlineJoinFraction * diagonal; }

bool join_outline(const std::vector<Stroke>& pieces, Stroke& out, JoinProblem& problem) {
  out = Stroke{};
  if (!check_counts(pieces, problem)) return false;
  Box2 box;
  for (const Stroke& s : pieces)
    for (Vec2 p : s.points) box.add(p);
  const double diagonal = length(box.size());
  const double tolerance = outline_join_tolerance(diagonal);
  // Points this close are one point drawn twice (rounding in a drawing program's transforms).
  const double same = 1e-9 * diagonal;
  std::vector<std::size_t> partner;
  if (!pair_ends(pieces, tolerance, partner, problem)) return false;
  // Walk the loop from stroke 1 as drawn: leave each stroke by its other end, enter the
  // stroke whose end is paired with it.
  std::vector<bool> visited(pieces.size(), false);
  out.offset = pieces.front().offset;
  std::size_t entry = 0;
  while (!visited[entry / 2]) {
    visited[entry / 2] = true;
    append_stroke(pieces[entry / 2], entry % 2 == 1, same, out);
    entry = partner[entry ^ 1];
  }
  for (std::size_t i = 0; i < pieces.size(); ++i)
    if (!visited[i])
      return fail(problem, pieces[i].offset,
                  stroke_name(i) + " of the outline is not on the loop that " + stroke_name(0) +
                      " closes: the strokes make separate loops, and an outline is one");
  if (out.points.size() > 1 && distance(out.points.back(), out.points.front()) <= same) {
    out.points.pop_back();
    out.point_offsets.pop_back();
  }
  return true;
}

}  // namespace orchid

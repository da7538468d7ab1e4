// Joining an outline drawn in several open strokes: half the participants of the
// sculpture paper's study (section 8) drew an outline in more than one stroke. Each
// stroke end is paired with the one other end within the tolerance; the pairs must
// chain every stroke into one loop, walked from the first stroke in its drawn direction.
// Ends that pass each other at a joint are cut where they cross (an overshoot is as
// common as a gap in strokes drawn by hand, the paper's section 3).
#include "document/join_outline.h"

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <optional>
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

// A copy of stroke `index`, backward or as drawn, each point with its number in it.
Stroke oriented(const std::vector<Stroke>& pieces, std::size_t index, bool backward) {
  const Stroke& s = pieces[index];
  Stroke out;
  out.offset = s.offset;
  const std::size_t n = s.points.size();
  for (std::size_t k = 0; k < n; ++k) {
    const std::size_t i = backward ? n - 1 - k : k;
    out.points.push_back(s.points[i]);
    out.point_offsets.push_back(point_offset(s, i));
    out.joined_stroke.push_back(index);
    out.joined_point.push_back(i);
  }
  return out;
}

// Where segment ab meets segment cd: the fraction along ab, or nullopt (parallel ones too).
std::optional<double> segments_meet(Vec2 a, Vec2 b, Vec2 c, Vec2 d) {
  const Vec2 r = b - a, s = d - c;
  const double denom = cross(r, s);
  if (denom == 0) return std::nullopt;
  const double t = cross(c - a, s) / denom, u = cross(c - a, r) / denom;
  if (!(t >= 0 && t <= 1 && u >= 0 && u <= 1)) return std::nullopt;
  return t;
}

// How many segments at a stroke's end are searched for an overshoot: those with a point
// within `tolerance` of the end, at most half the stroke's (its other end has its own
// joint) and at most kMaxJointSegments (a stroke scribbled in place cannot make it slow).
constexpr std::size_t kMaxJointSegments = 256;
std::size_t joint_segments(const std::vector<Vec2>& points, bool at_end, double tolerance) {
  const std::size_t n = points.size(), limit = std::min(n / 2, kMaxJointSegments);
  const Vec2 end = at_end ? points.back() : points.front();
  std::size_t k = 0;
  while (k < limit && distance(at_end ? points[n - 1 - k] : points[k], end) <= tolerance) ++k;
  return std::max<std::size_t>(k, 1);
}

// Where ends pass each other at a joint: segment `from_end` counted back from a's end
// (points na-2-i to na-1-i) crosses segment `from_start` of b's (points j to j+1) at `at`.
struct Overshoot {
  std::size_t from_end = 0, from_start = 0;
  Vec2 at;
};

// Ends that pass each other at a joint (pen strokes overshoot as often as they fall
// short): the crossing of a segment near the end of `a` with one near the start of `b`
// nearest the joint (fewest segments cut). A joint drawn exactly has none. When `a` and
// `b` are one stroke closing by itself, its segments must be apart.
std::optional<Overshoot> find_overshoot(const Stroke& a, const Stroke& b, bool one_stroke, double tolerance,
                                        double same) {
  // A stroke cut to one point at its other end (a crossing on its drawn point) has no
  // segment left to cross.
  if (a.points.size() < 2 || b.points.size() < 2) return std::nullopt;
  if (distance(a.points.back(), b.points.front()) <= same) return std::nullopt;
  const std::size_t na = a.points.size(), ka = joint_segments(a.points, true, tolerance);
  const std::size_t kb = joint_segments(b.points, false, tolerance);
  for (std::size_t sum = 0; sum + 1 < ka + kb; ++sum)
    for (std::size_t i = 0; i <= sum && i < ka; ++i) {
      const std::size_t j = sum - i;
      if (j >= kb || (one_stroke && j + 2 >= na - 1 - i)) continue;
      const Vec2 a0 = a.points[na - 2 - i], a1 = a.points[na - 1 - i];
      if (const auto t = segments_meet(a0, a1, b.points[j], b.points[j + 1])) return Overshoot{i, j, lerp(a0, a1, *t)};
    }
  return std::nullopt;
}

// A point's sources (offset, stroke, number), each kept beside its point.
std::vector<std::vector<std::size_t>*> sources(Stroke& s) {
  return {&s.point_offsets, &s.joined_stroke, &s.joined_point};
}

// Cuts a's overshoot: it ends at the crossing (with its segment's first point's sources).
void cut_end(Stroke& a, const Overshoot& o, double same) {
  const std::size_t keep = a.points.size() - 1 - o.from_end;
  a.points.resize(keep);
  for (auto* v : sources(a)) v->resize(keep);
  if (distance(a.points.back(), o.at) <= same) return;  // crossed at a drawn point
  a.points.push_back(o.at);
  for (auto* v : sources(a)) v->push_back(v->back());
}

// Cuts b's overshoot: it starts at the crossing (with its segment's first point's sources).
void cut_start(Stroke& b, const Overshoot& o, double same) {
  b.points.erase(b.points.begin(), b.points.begin() + static_cast<std::ptrdiff_t>(o.from_start + 1));
  const bool on_drawn_point = distance(b.points.front(), o.at) <= same;
  for (auto* v : sources(b))
    v->erase(v->begin(), v->begin() + static_cast<std::ptrdiff_t>(o.from_start + (on_drawn_point ? 1 : 0)));
  if (!on_drawn_point) b.points.insert(b.points.begin(), o.at);
}

// The joints' overshoots cut, joint k being loop[k]'s end and loop[k+1]'s start. Each
// search keeps to its half of each stroke, so one joint's cut leaves the other's
// segments in place; a stroke closing by itself is cut at both ends at once.
void cut_overshoots(std::vector<Stroke>& loop, double tolerance, double same) {
  if (loop.size() == 1) {
    if (const auto o = find_overshoot(loop[0], loop[0], true, tolerance, same)) {
      cut_end(loop[0], *o, same);
      cut_start(loop[0], *o, same);
    }
    return;
  }
  for (std::size_t k = 0; k < loop.size(); ++k) {
    Stroke& a = loop[k];
    Stroke& b = loop[(k + 1) % loop.size()];
    if (const auto o = find_overshoot(a, b, false, tolerance, same)) {
      cut_end(a, *o, same);
      cut_start(b, *o, same);
    }
  }
}

// Appends a stroke's points to `out`; a first point on the last one appended (a joint
// drawn exactly, or cut at an overshoot) is left out.
void append_stroke(const Stroke& s, double same, Stroke& out) {
  for (std::size_t i = 0; i < s.points.size(); ++i) {
    if (i == 0 && !out.points.empty() && distance(out.points.back(), s.points[i]) <= same) continue;
    out.points.push_back(s.points[i]);
    out.point_offsets.push_back(s.point_offsets[i]);
    out.joined_stroke.push_back(s.joined_stroke[i]);
    out.joined_point.push_back(s.joined_point[i]);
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
  std::vector<Stroke> loop;
  out.offset = pieces.front().offset;
  std::size_t entry = 0;
  while (!visited[entry / 2]) {
    visited[entry / 2] = true;
    loop.push_back(oriented(pieces, entry / 2, entry % 2 == 1));
    entry = partner[entry ^ 1];
  }
  for (std::size_t i = 0; i < pieces.size(); ++i)
    if (!visited[i])
      return fail(problem, pieces[i].offset,
                  stroke_name(i) + " of the outline is not on the loop that " + stroke_name(0) +
                      " closes: the strokes make separate loops, and an outline is one");
  cut_overshoots(loop, tolerance, same);
  for (const Stroke& s : loop) append_stroke(s, same, out);
  if (out.points.size() > 1 && distance(out.points.back(), out.points.front()) <= same) {
    out.points.pop_back();
    out.point_offsets.pop_back();
    out.joined_stroke.pop_back();
    out.joined_point.pop_back();
  }
  if (pieces.size() == 1) out.joined_stroke.clear(), out.joined_point.clear();  // drawn as one
  return true;
}

}  // namespace orchid

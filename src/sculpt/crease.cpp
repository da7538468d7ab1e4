// A crease cuts the outline in two (sculpture paper sections 5 and 9): a straight line or
// a polyline (a curved crease) drawn from outside the part, across it, to outside again.
#include "sculpt/crease.h"

#include <algorithm>
#include <cmath>
#include <string>
#include <utility>

#include "geometry/polyline.h"

namespace orchid {
namespace {

// Where segment `segment` of the line crosses edge `edge` of the ring, at `t` along the
// line (the segment's index plus the fraction along it).
struct Hit {
  std::size_t edge;
  std::size_t segment;
  double t;
  Vec2 p;
};

// Every crossing of the polyline `line` with the ring, in order along the line;
// crossings within `eps` of one another count once.
std::vector<Hit> crossings(const std::vector<Vec2>& ring, const std::vector<Vec2>& line, double eps) {
  const std::size_t n = ring.size();
  std::vector<Hit> hits;
  for (std::size_t k = 0; k + 1 < line.size(); ++k) {
    const Vec2 a = line[k], b = line[k + 1];
    for (std::size_t i = 0; i < n; ++i) {
      const Vec2 p = ring[i], q = ring[(i + 1) % n];
      const double den = cross(b - a, q - p);
      if (den == 0) continue;
      const double t = cross(p - a, q - p) / den, u = cross(p - a, b - a) / den;
      if (t < 0 || t > 1 || u < 0 || u > 1) continue;
      const Hit h{i, k, static_cast<double>(k) + t, p + (q - p) * u};
      // A line through a ring vertex (or bending on the outline) meets two edges: one crossing.
      if (std::any_of(hits.begin(), hits.end(), [&](const Hit& o) { return distance(o.p, h.p) <= eps; })) continue;
      hits.push_back(h);
    }
  }
  std::sort(hits.begin(), hits.end(), [](const Hit& x, const Hit& y) { return x.t < y.t; });
  return hits;
}

// Whether the closed segments ab and cd meet (cross or touch).
bool segments_meet(Vec2 a, Vec2 b, Vec2 c, Vec2 d) {
  const double d1 = cross(b - a, c - a), d2 = cross(b - a, d - a);
  const double d3 = cross(d - c, a - c), d4 = cross(d - c, b - c);
  if (((d1 > 0 && d2 < 0) || (d1 < 0 && d2 > 0)) && ((d3 > 0 && d4 < 0) || (d3 < 0 && d4 > 0))) return true;
  auto on = [](Vec2 p, Vec2 q, Vec2 r, double o) {  // r on pq, given o = cross(q - p, r - p)
    return o == 0 && std::min(p.x, q.x) <= r.x && r.x <= std::max(p.x, q.x) && std::min(p.y, q.y) <= r.y &&
           r.y <= std::max(p.y, q.y);
  };
  return on(a, b, c, d1) || on(a, b, d, d2) || on(c, d, a, d3) || on(c, d, b, d4);
}

// The first pair of the line's segments (i < j) that meet other than where neighbours
// join: the line crosses itself, touches itself or doubles back. nullopt if none.
std::optional<std::pair<std::size_t, std::size_t>> self_meeting(const std::vector<Vec2>& line) {
  for (std::size_t i = 0; i + 1 < line.size(); ++i)
    for (std::size_t j = i + 1; j + 1 < line.size(); ++j) {
      const Vec2 a = line[i], b = line[i + 1], c = line[j], d = line[j + 1];
      if (j == i + 1) {
        if (cross(b - a, d - c) == 0 && dot(b - a, d - c) < 0) return std::make_pair(i, j);  // doubles back
      } else if (segments_meet(a, b, c, d)) {
        return std::make_pair(i, j);
      }
    }
  return std::nullopt;
}

// The line clipped to the part: the crossing h0, the line's points between, the crossing h1.
std::vector<Vec2> clipped(const std::vector<Vec2>& line, const Hit& h0, const Hit& h1, double eps) {
  std::vector<Vec2> hinge{h0.p};
  for (std::size_t k = h0.segment + 1; k <= h1.segment; ++k)
    if (distance(line[k], hinge.back()) > eps && distance(line[k], h1.p) > eps) hinge.push_back(line[k]);
  hinge.push_back(h1.p);
  return hinge;
}

// The piece from crossing h0 round the ring to h1, closed by `back`: the clipped line's
// points between the crossings, in order from h1 back to h0.
FoldableArea piece_between(const std::vector<Vec2>& ring, const Hit& h0, const Hit& h1, const std::vector<Vec2>& back) {
  const std::size_t n = ring.size();
  FoldableArea area;
  area.ring_begin = static_cast<std::uint32_t>((h0.edge + 1) % n);
  area.ring_end = static_cast<std::uint32_t>(h1.edge);
  area.polygon.push_back(h0.p);
  for (std::size_t i = (h0.edge + 1) % n;; i = (i + 1) % n) {
    area.polygon.push_back(ring[i]);
    if (i == h1.edge) break;
  }
  area.polygon.push_back(h1.p);
  area.polygon.insert(area.polygon.end(), back.begin(), back.end());
  area.area = signed_area(area.polygon);
  return area;
}

double distance_to_polyline(Vec2 p, const std::vector<Vec2>& line) {
  double d = distance(p, line[0]);
  for (std::size_t k = 0; k + 1 < line.size(); ++k) d = std::min(d, distance_to_segment(p, line[k], line[k + 1]));
  return d;
}

double length_of(const std::vector<Vec2>& line) {
  double l = 0;
  for (std::size_t k = 0; k + 1 < line.size(); ++k) l += distance(line[k], line[k + 1]);
  return l;
}

// The line's points with each repeat of its predecessor dropped.
std::vector<Vec2> without_repeats(const std::vector<Vec2>& line) {
  std::vector<Vec2> out;
  for (Vec2 p : line)
    if (out.empty() || p != out.back()) out.push_back(p);
  return out;
}

}  // namespace

std::vector<Vec2> crease_hinge(const Crease& crease) { return crease.hinge; }

std::optional<Crease> make_crease(const Operation& op, const CreaseOp& crease, const std::vector<Vec2>& ring,
                                  Problems& problems) {
  Box2 box;
  for (Vec2 p : ring) box.add(p);
  const double eps = 1e-7 * length(box.size());
  const std::vector<Vec2> line = without_repeats(crease.line);
  auto refuse = [&](std::size_t at, const std::string& why) {
    op.problem(problems, at, why);
    return std::nullopt;
  };
  const std::string how = "; draw it from outside the part, across it, to outside again";
  if (line.size() < 2) return refuse(crease.line_offset, "a crease \"line\" needs 2 distinct points");
  if (const auto meet = self_meeting(line))
    return refuse(crease.line_offset, "the crease crosses itself (its segments " + std::to_string(meet->first + 1) +
                                          " and " + std::to_string(meet->second + 1) + " meet); draw it without a loop");
  const std::vector<Hit> hits = crossings(ring, line, eps);
  if (hits.size() != 2)
    return refuse(crease.line_offset, "the crease does not cut the outline in two (it crosses the outline " +
                                          std::to_string(hits.size()) + " times" + how + ")");
  Crease made;
  made.hinge = clipped(line, hits[0], hits[1], eps);
  if (length_of(made.hinge) <= eps ||
      !point_in_ring(ring, (made.hinge[0] + made.hinge[1]) * 0.5))
    return refuse(crease.line_offset, "the crease runs outside the part between the places it crosses the outline" + how);
  if (!point_in_ring(ring, crease.side)) return refuse(crease.side_offset, "the \"side\" to lift is outside the outline");
  if (distance_to_polyline(crease.side, made.hinge) <= 1e-9 * length_of(line))
    return refuse(crease.side_offset, "the \"side\" to lift lies on the crease line");
  made.axis.kind = FoldAxis::Kind::Crease;
  made.axis.from = hits[0].p, made.axis.to = hits[1].p;
  const std::vector<Vec2> forward(made.hinge.begin() + 1, made.hinge.end() - 1);
  const std::vector<Vec2> backward(forward.rbegin(), forward.rend());
  std::optional<std::size_t> lifted;
  for (std::size_t side = 0; side < 2; ++side) {
    made.pieces[side] = piece_between(ring, hits[side], hits[1 - side], side == 0 ? backward : forward);
    if (!(made.pieces[side].area > eps * length(box.size())))
      return refuse(crease.line_offset, "the crease cuts off no part of the outline" + how);
    if (point_in_ring(made.pieces[side].polygon, crease.side)) lifted = side;
  }
  // Inside the outline and off the line, "side" is in one piece but for rounding at the
  // outline itself.
  if (!lifted) return refuse(crease.side_offset, "the \"side\" to lift is in neither piece the crease cuts");
  made.lifted = *lifted;
  return made;
}

}  // namespace orchid

// A crease cuts the outline in two (sculpture paper section 9).
#include "sculpt/crease.h"

#include <algorithm>
#include <cmath>
#include <string>

#include "geometry/polyline.h"

namespace orchid {
namespace {

// Where the line a -> b crosses edge `edge` of the ring, at `t` along the line.
struct Hit {
  std::size_t edge;
  double t;
  Vec2 p;
};

// Every crossing of the line a -> b with the ring, in order along the line; crossings
// within `eps` of one another count once.
std::vector<Hit> crossings(const std::vector<Vec2>& ring, Vec2 a, Vec2 b, double eps) {
  const std::size_t n = ring.size();
  std::vector<Hit> hits;
  for (std::size_t i = 0; i < n; ++i) {
    const Vec2 p = ring[i], q = ring[(i + 1) % n];
    const double den = cross(b - a, q - p);
    if (den == 0) continue;
    const double t = cross(p - a, q - p) / den, u = cross(p - a, b - a) / den;
    if (t < 0 || t > 1 || u < 0 || u > 1) continue;
    const Hit h{i, t, p + (q - p) * u};
    // A line through a ring vertex meets both its edges: one crossing.
    if (std::any_of(hits.begin(), hits.end(), [&](const Hit& o) { return distance(o.p, h.p) <= eps; })) continue;
    hits.push_back(h);
  }
  std::sort(hits.begin(), hits.end(), [](const Hit& x, const Hit& y) { return x.t < y.t; });
  return hits;
}

// The piece from crossing h0 round the ring to h1, closed by the crease.
FoldableArea piece_between(const std::vector<Vec2>& ring, const Hit& h0, const Hit& h1) {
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
  area.area = signed_area(area.polygon);
  return area;
}

}  // namespace

std::optional<Crease> make_crease(const Operation& op, const CreaseOp& crease, const std::vector<Vec2>& ring,
                                  Problems& problems) {
  Box2 box;
  for (Vec2 p : ring) box.add(p);
  const double eps = 1e-7 * length(box.size());
  const Vec2 a = crease.line[0], b = crease.line[1];
  const std::vector<Hit> hits = crossings(ring, a, b, eps);
  auto refuse = [&](std::size_t at, const std::string& why) {
    op.problem(problems, at, why);
    return std::nullopt;
  };
  const std::string how = "; draw it from outside the part, across it, to outside again";
  if (hits.size() != 2)
    return refuse(crease.line_offset, "the crease does not cut the outline in two (it crosses the outline " +
                                          std::to_string(hits.size()) + " times" + how + ")");
  if (distance(hits[0].p, hits[1].p) <= eps || !point_in_ring(ring, (hits[0].p + hits[1].p) * 0.5))
    return refuse(crease.line_offset, "the crease runs outside the part between the places it crosses the outline" + how);
  if (!point_in_ring(ring, crease.side)) return refuse(crease.side_offset, "the \"side\" to lift is outside the outline");
  if (std::fabs(cross(b - a, crease.side - a)) <= 1e-9 * length(b - a) * length(b - a))
    return refuse(crease.side_offset, "the \"side\" to lift lies on the crease line");
  Crease made;
  made.axis.kind = FoldAxis::Kind::Crease;
  made.axis.from = hits[0].p, made.axis.to = hits[1].p;
  std::optional<std::size_t> lifted;
  for (std::size_t side = 0; side < 2; ++side) {
    made.pieces[side] = piece_between(ring, hits[side], hits[1 - side]);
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

std::vector<Vec2> crease_hinge(const Crease& crease) { return {crease.axis.from, crease.axis.to}; }

}  // namespace orchid

// Hinge lines cut to a cutout (sculpture paper sections 6.4 and 9). See hinge_cut.h.
#include "cutout/hinge_cut.h"

#include <algorithm>
#include <cmath>
#include <map>
#include <utility>

#include "geometry/polyline.h"

namespace orchid {
namespace {

// Where a hinge segment stops along its way, t from 0 at its start to 1 at its end: a
// ring vertex, a point on ring edge `edge`, or a point inside (its own ends).
struct Stop {
  double t = 0;
  Vec2 p;
  std::uint32_t ring_vertex = HingeCut::kInside;
  std::uint32_t edge = HingeCut::kInside;
  int rank() const { return ring_vertex != HingeCut::kInside ? 2 : edge != HingeCut::kInside ? 1 : 0; }
};

// A stretch of a hinge inside the part, between two vertices, with the places along it
// (t, vertex) where other hinges cross or touch it.
struct Piece {
  std::uint32_t u, v;
  Vec2 a, b;
  std::vector<std::pair<double, std::uint32_t>> cuts;
};

// Whether segment ab properly crosses cd: the intersection's parameters along each.
bool crossing(Vec2 a, Vec2 b, Vec2 c, Vec2 d, double& t, double& u) {
  const double den = cross(b - a, d - c);
  if (den == 0) return false;
  t = cross(c - a, d - c) / den;
  u = cross(c - a, b - a) / den;
  return true;
}

class Cutter {
 public:
  Cutter(const std::vector<Vec2>& ring, double spacing, std::size_t max_crossings)
      : ring_(ring), n_(static_cast<std::uint32_t>(ring.size())), spacing_(spacing), snap_(1e-6 * spacing),
        crossings_left_(max_crossings) {}

  void add_hinge(const std::vector<Vec2>& line) {
    for (std::size_t k = 0; k + 1 < line.size(); ++k)
      if (distance(line[k], line[k + 1]) > snap_) add_segment(line[k], line[k + 1]);
  }

  HingeCut finish() {
    cut_crossings();
    if (cut_.too_many_crossings) return std::move(cut_);
    for (Piece& piece : pieces_) divide(piece);
    return std::move(cut_);
  }

 private:
  // The vertex of a stop: its ring vertex, or its point (numbered once, after the ring).
  std::uint32_t vertex_of(const Stop& s) {
    if (s.ring_vertex != HingeCut::kInside) return s.ring_vertex;
    return new_point(s.p, s.edge);
  }
  std::uint32_t new_point(Vec2 p, std::uint32_t edge) {
    const auto [it, added] = known_.try_emplace({p.x, p.y}, n_ + static_cast<std::uint32_t>(cut_.points.size()));
    if (added) {
      cut_.points.push_back(p);
      cut_.on_edge.push_back(edge);
    }
    return it->second;
  }
  Vec2 position(std::uint32_t vertex) const { return vertex < n_ ? ring_[vertex] : cut_.points[vertex - n_]; }

  std::vector<Stop> stops_of(Vec2 p, Vec2 q) const;
  void add_segment(Vec2 p, Vec2 q);
  void cut_crossings();
  void divide(Piece& piece);

  const std::vector<Vec2>& ring_;
  std::uint32_t n_;
  double spacing_, snap_;
  std::size_t crossings_left_;
  HingeCut cut_;
  std::vector<Piece> pieces_;
  std::map<std::pair<double, double>, std::uint32_t> known_;  // new points by position
};

// The places where segment pq meets the ring, and its ends, in order along it; places
// within snap_ of one another are one, the ring vertex among them first, then a point on
// an edge.
std::vector<Stop> Cutter::stops_of(Vec2 p, Vec2 q) const {
  const Vec2 d = q - p;
  const double len2 = dot(d, d), slack = snap_ / std::sqrt(len2);
  std::vector<Stop> stops{{0, p}, {1, q}};
  for (std::uint32_t i = 0; i < n_; ++i) {
    const Vec2 a = ring_[i], b = ring_[(i + 1) % n_];
    if (distance_to_segment(a, p, q) <= snap_) stops.push_back({std::clamp(dot(a - p, d) / len2, 0.0, 1.0), a, i});
    double t = 0, u = 0;
    if (!crossing(p, q, a, b, t, u) || t < -slack || t > 1 + slack || u <= 0 || u >= 1) continue;
    const Vec2 x = a + (b - a) * u;
    if (distance(x, a) <= snap_ || distance(x, b) <= snap_) continue;  // the vertex's stop
    stops.push_back({std::clamp(t, 0.0, 1.0), x, HingeCut::kInside, i});
  }
  std::sort(stops.begin(), stops.end(), [](const Stop& x, const Stop& y) { return x.t < y.t; });
  std::vector<Stop> merged;
  for (const Stop& s : stops) {
    if (!merged.empty() && distance(merged.back().p, s.p) <= snap_) {
      if (s.rank() > merged.back().rank()) merged.back() = s;
      continue;
    }
    merged.push_back(s);
  }
  return merged;
}

// The stretches of pq between its stops that lie inside the part, off its outline.
void Cutter::add_segment(Vec2 p, Vec2 q) {
  const std::vector<Stop> stops = stops_of(p, q);
  for (std::size_t k = 0; k + 1 < stops.size(); ++k) {
    const Stop &s0 = stops[k], &s1 = stops[k + 1];
    const Vec2 mid = (s0.p + s1.p) * 0.5;
    if (!point_in_ring(ring_, mid) || distance(nearest_point_on_ring(ring_, mid), mid) <= snap_) continue;
    const std::uint32_t u = vertex_of(s0), v = vertex_of(s1);
    if (u == v) continue;
    pieces_.push_back({u, v, position(u), position(v), {}});
    cut_.pieces.push_back({position(u), position(v)});
  }
}

// Where two pieces cross, a new point cuts both; where one's end touches the other, that
// end cuts it.
void Cutter::cut_crossings() {
  for (std::size_t i = 0; i < pieces_.size(); ++i)
    for (std::size_t j = i + 1; j < pieces_.size(); ++j) {
      Piece &x = pieces_[i], &y = pieces_[j];
      for (auto [end, other] : {std::pair{&x, &y}, std::pair{&y, &x}})
        for (std::uint32_t w : {end->u, end->v}) {
          if (w == other->u || w == other->v) continue;
          const Vec2 p = position(w), d = other->b - other->a;
          const double along = dot(p - other->a, d) / dot(d, d), slack = snap_ / length(d);
          if (along > slack && along < 1 - slack && distance_to_segment(p, other->a, other->b) <= snap_)
            other->cuts.push_back({along, w});
        }
      double t = 0, u = 0;
      if (!crossing(x.a, x.b, y.a, y.b, t, u)) continue;
      const Vec2 at = x.a + (x.b - x.a) * t;
      const bool near_end = std::min({distance(at, x.a), distance(at, x.b), distance(at, y.a), distance(at, y.b)}) <= snap_;
      if (t <= 0 || t >= 1 || u <= 0 || u >= 1 || near_end) continue;
      if (crossings_left_-- == 0) {
        cut_.too_many_crossings = true;
        return;
      }
      const std::uint32_t w = new_point(at, HingeCut::kInside);
      x.cuts.push_back({t, w});
      y.cuts.push_back({u, w});
    }
}

// The piece as edges: cut where others meet it, each stretch in equal steps of about a
// spacing.
void Cutter::divide(Piece& piece) {
  std::sort(piece.cuts.begin(), piece.cuts.end());
  std::vector<std::uint32_t> chain{piece.u};
  for (const auto& [t, w] : piece.cuts)
    if (w != chain.back()) chain.push_back(w);
  if (chain.back() != piece.v) chain.push_back(piece.v);
  for (std::size_t k = 0; k + 1 < chain.size(); ++k) {
    const Vec2 a = position(chain[k]), b = position(chain[k + 1]);
    const auto steps = std::max<long>(1, std::lround(distance(a, b) / spacing_));
    std::uint32_t from = chain[k];
    for (long s = 1; s <= steps; ++s) {
      const std::uint32_t to =
          s == steps ? chain[k + 1] : new_point(a + (b - a) * (static_cast<double>(s) / static_cast<double>(steps)), HingeCut::kInside);
      cut_.segments.push_back({from, to});
      from = to;
    }
  }
}

// The polyline without the points that lie on the line through their neighbours (within
// a billionth of its length): a straight line drawn in several pieces is one hinge, meshed
// as the same line drawn with two points is.
std::vector<Vec2> without_collinear(const std::vector<Vec2>& line) {
  if (line.size() < 3) return line;
  std::vector<Vec2> kept{line.front()};
  for (std::size_t i = 1; i + 1 < line.size(); ++i) {
    const Vec2 a = kept.back(), p = line[i], b = line[i + 1];
    if (std::fabs(cross(b - a, p - a)) > 1e-9 * dot(b - a, b - a) || dot(p - a, b - p) <= 0) kept.push_back(p);
  }
  kept.push_back(line.back());
  return kept;
}

}  // namespace

HingeCut cut_hinges(const std::vector<Vec2>& ring, const std::vector<std::vector<Vec2>>& hinges, double spacing,
                    std::size_t max_crossings) {
  if (ring.size() < 3 || !(spacing > 0)) return {};
  Cutter cutter(ring, spacing, max_crossings);
  for (const std::vector<Vec2>& line : hinges) cutter.add_hinge(without_collinear(line));
  return cutter.finish();
}

std::vector<std::uint32_t> outline_loop(const std::vector<Vec2>& ring, const HingeCut& cut) {
  const std::size_t ring_size = ring.size();
  std::vector<std::vector<std::uint32_t>> along(ring_size);
  for (std::size_t k = 0; k < cut.points.size(); ++k)
    if (cut.on_edge[k] != HingeCut::kInside) along[cut.on_edge[k]].push_back(static_cast<std::uint32_t>(ring_size + k));
  std::vector<std::uint32_t> loop;
  loop.reserve(ring_size + cut.points.size());
  for (std::uint32_t i = 0; i < ring_size; ++i) {
    loop.push_back(i);
    auto& mine = along[i];
    const Vec2 start = ring[i];
    std::sort(mine.begin(), mine.end(), [&](std::uint32_t x, std::uint32_t y) {
      return distance(cut.points[x - ring_size], start) < distance(cut.points[y - ring_size], start);
    });
    loop.insert(loop.end(), mine.begin(), mine.end());
  }
  return loop;
}

}  // namespace orchid

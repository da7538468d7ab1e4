// Index arithmetic on a ring of n vertices (an outline, or the first n vertices of a
// FlatMesh): vertex i is followed by i + 1 and the last by vertex 0.
#pragma once

#include <cstddef>
#include <cstdint>

namespace orchid {

// How many steps forward (counter-clockwise) from vertex s to vertex e: 0 to n - 1.
inline std::size_t ring_steps(std::uint32_t s, std::uint32_t e, std::size_t n) { return (e + n - s) % n; }

// Whether vertex i lies on the stretch of the ring from s forward to e, both included
// (the whole ring when s == e + 1; only s when s == e).
inline bool in_ring_interval(std::uint32_t i, std::uint32_t s, std::uint32_t e, std::size_t n) {
  return ring_steps(s, i, n) <= ring_steps(s, e, n);
}

// Whether u and v are next to each other on the ring, that is, joined by a ring edge.
inline bool ring_neighbours(std::uint32_t u, std::uint32_t v, std::size_t n) {
  return (u + 1) % n == v || (v + 1) % n == u;
}

}  // namespace orchid

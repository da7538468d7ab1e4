// Path data shaped like what Inkscape 1.2 writes for a hand-drawn shape (A4 drawing in mm,
// viewBox 0 0 210 297): relative commands, coordinates with six decimals, a command
// letter written once for a run of the same command, mostly freehand cubics with a few
// smooth cubics, lines and arcs. Deterministic, for benchmarks and instruction counts.
#pragma once

#include <cmath>
#include <cstdio>
#include <string>

namespace orchid::bench {

// Two closed subpaths (a wavy ring round (105, 148) and a small one inside it) of
// `commands` commands in all, about 80% of them c, then s, l, h, v and a.
inline std::string inkscape_like_path(int commands) {
  std::string d;
  char buf[160];
  const int ring = commands - commands / 10;
  auto point = [](int i, int n, double r, double waves) {
    const double t = 2 * M_PI * i / n, rr = r * (1 + 0.08 * std::sin(waves * t));
    return std::pair{105 + rr * std::cos(t), 148 + rr * std::sin(t)};
  };
  auto x0 = point(0, ring, 60, 7);
  std::snprintf(buf, sizeof buf, "m %.6f,%.6f", x0.first, x0.second);
  d += buf;
  char last = 0;
  for (int i = 1; i <= ring; ++i) {
    const auto p = point(i - 1, ring, 60, 7), q = point(i % ring, ring, 60, 7);
    const double dx = q.first - p.first, dy = q.second - p.second;
    const char kind = i % 20 == 0 ? 'l' : i % 10 == 5 ? 's' : 'c';
    if (kind != last) d += std::string(" ") + kind;
    last = kind;
    if (kind == 'c')
      std::snprintf(buf, sizeof buf, " %.6f,%.6f %.6f,%.6f %.6f,%.6f", dx / 3 - dy / 9, dy / 3 + dx / 9,
                    2 * dx / 3 - dy / 9, 2 * dy / 3 + dx / 9, dx, dy);
    else if (kind == 's')
      std::snprintf(buf, sizeof buf, " %.6f,%.6f %.6f,%.6f", 2 * dx / 3 + dy / 9, 2 * dy / 3 - dx / 9, dx, dy);
    else
      std::snprintf(buf, sizeof buf, " %.6f,%.6f", dx, dy);
    d += buf;
  }
  d += " z m 95,140 h 10 v 8 a 3.5,3.5 0 0 1 -3.5,3.5 h -3 a 3.5,3.5 0 0 1 -3.5,-3.5";
  for (int i = 0; i < commands - ring - 7; ++i) d += i % 2 ? " a 0.75,0.5 0 0 1 0,-1.5" : " a 0.75,0.5 0 0 0 0,1.5";
  return d + " z";
}

}  // namespace orchid::bench

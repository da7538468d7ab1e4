#include "shapes.h"

#include <cmath>

namespace orchid::test {

std::vector<Vec2> circle(std::size_t n, double r, Vec2 c) {
  std::vector<Vec2> out;
  for (std::size_t i = 0; i < n; ++i) {
    const double t = 2 * M_PI * static_cast<double>(i) / static_cast<double>(n);
    out.push_back({c.x + r * std::cos(t), c.y + r * std::sin(t)});
  }
  return out;
}

std::vector<Vec2> rectangle(double w, double h, Vec2 lo) {
  return {lo, {lo.x + w, lo.y}, {lo.x + w, lo.y + h}, {lo.x, lo.y + h}};
}

std::vector<Vec2> wavy(std::size_t n, double r, double a, int k) {
  std::vector<Vec2> out;
  for (std::size_t i = 0; i < n; ++i) {
    const double t = 2 * M_PI * static_cast<double>(i) / static_cast<double>(n);
    const double rr = r * (1 + a * std::sin(k * t));
    out.push_back({rr * std::cos(t), rr * std::sin(t)});
  }
  return out;
}

std::vector<Vec2> dumbbell(double spacing) {
  // Two discs of radius 10 centred at x = -15 and x = +15, joined by a neck 4 wide.
  std::vector<Vec2> out;
  const double neck = 2, r = 10;
  const double a = std::asin(neck / r);  // where the neck leaves each disc
  auto arc = [&](Vec2 c, double from, double to) {
    const int n = static_cast<int>(std::ceil(std::fabs(to - from) * r / spacing));
    for (int i = 0; i < n; ++i) {
      const double t = from + (to - from) * i / n;
      out.push_back({c.x + r * std::cos(t), c.y + r * std::sin(t)});
    }
  };
  const double x_join = 15 - r * std::cos(a);
  auto line = [&](Vec2 p, Vec2 q) {
    const int n = static_cast<int>(std::ceil(distance(p, q) / spacing));
    for (int i = 0; i < n; ++i) out.push_back(lerp(p, q, static_cast<double>(i) / n));
  };
  arc({15, 0}, M_PI + a, 3 * M_PI - a);   // right disc, counter-clockwise from its lower neck join
  line({x_join, neck}, {-x_join, neck});  // top of the neck, right to left
  arc({-15, 0}, a, 2 * M_PI - a);         // left disc
  line({-x_join, -neck}, {x_join, -neck});
  return out;
}

}  // namespace orchid::test

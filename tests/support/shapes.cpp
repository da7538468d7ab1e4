#include "shapes.h"

#include <cmath>
#include <random>

#include "geometry/polyline.h"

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

std::vector<Vec2> mitten() {
  return {{0.0, 0.0},    {6.0, -0.5},   {11.0, 0.5},   {13.0, 5.0},  {13.5, 12.0}, {13.0, 20.0},  {11.0, 26.0},
          {7.0, 29.0},   {2.0, 29.5},   {-3.0, 28.0},  {-6.0, 24.0}, {-7.0, 18.0}, {-7.5, 14.0},  {-10.0, 16.5},
          {-14.0, 18.5}, {-17.0, 17.5}, {-17.5, 14.5}, {-15.0, 10.5}, {-11.0, 6.0}, {-8.0, 2.5},   {-4.0, 0.5}};
}

std::vector<Vec2> star() {
  return {{0.0, 20.0},    {-4.7, 6.5}, {-19.0, 6.2}, {-7.6, -2.5}, {-11.8, -16.2},
          {0.0, -8.0},    {11.8, -16.2}, {7.6, -2.5}, {19.0, 6.2},  {4.7, 6.5}};
}

std::vector<Vec2> jittery(const std::vector<Vec2>& polygon, std::size_t n, double noise, unsigned seed) {
  std::mt19937 rng(seed);
  const std::size_t m = polygon.size();
  const double step = perimeter(polygon) / static_cast<double>(n);
  std::vector<Vec2> out;
  std::size_t edge = 0;
  double edge_start = 0;
  for (std::size_t k = 0; k < n; ++k) {
    const double s = step * static_cast<double>(k);
    while (edge + 1 < m && edge_start + distance(polygon[edge], polygon[edge + 1]) <= s) {
      edge_start += distance(polygon[edge], polygon[edge + 1]);
      ++edge;
    }
    const Vec2 a = polygon[edge], b = polygon[(edge + 1) % m];
    const double len = distance(a, b);
    const Vec2 normal{(b.y - a.y) / len, (a.x - b.x) / len};
    const double u = static_cast<double>(rng()) / 4294967296.0;  // mt19937's output is fixed by the standard
    out.push_back(lerp(a, b, (s - edge_start) / len) + normal * ((2 * u - 1) * noise));
  }
  return out;
}

}  // namespace orchid::test

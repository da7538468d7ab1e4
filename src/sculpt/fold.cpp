// Folds: Eq. 1 of the sculpture paper (section 6.4), its arc and rigidity options
// (section 6.5), and a length-keeping law for the stretch section 9 notes beyond 90 degrees.
#include "sculpt/fold.h"

#include <algorithm>
#include <cmath>

namespace orchid {

namespace {

// fold_profile with its exponent p = 4^(0.5 - arc) worked out once per fold: folds call
// it for every vertex, and Eq. 1's p = 1 needs no pow at all (the values are the same).
double profile_power(double arc) { return arc == 0.5 ? 1.0 : std::pow(4.0, 0.5 - arc); }

double profile_with(double t, double p, double rigidity) {
  t = std::clamp(t, 0.0, 1.0);
  return (1 - rigidity) * (p == 1.0 ? t : std::pow(t, p)) + rigidity;
}

}  // namespace

double fold_profile(double t, double arc, double rigidity) { return profile_with(t, profile_power(arc), rigidity); }

namespace {

// The isometric law's curve: at arc length s from the axis the sheet's tangent has
// turned by phi(s); x(s) = integral of cos phi, z(s) = integral of sin phi. Tabulated
// by Simpson's rule on 4096 steps; exact in closed form for Eq. 1's linear phi.
class Bend {
 public:
  Bend(const FoldSpec& f, double dmax) : f_(f), dmax_(dmax) {
    linear_ = f.arc == 0.5 && f.rigidity == 0;
    if (linear_ || dmax <= 0) return;
    x_.assign(kSteps + 1, 0.0);
    z_.assign(kSteps + 1, 0.0);
    const double h = dmax / kSteps;
    const double p = profile_power(f.arc);
    auto phi = [&](double s) { return f.angle * profile_with(s / dmax, p, f.rigidity); };
    for (int i = 0; i < kSteps; ++i) {
      const double a = i * h, m = a + h / 2, b = a + h;
      x_[i + 1] = x_[i] + h / 6 * (std::cos(phi(a)) + 4 * std::cos(phi(m)) + std::cos(phi(b)));
      z_[i + 1] = z_[i] + h / 6 * (std::sin(phi(a)) + 4 * std::sin(phi(m)) + std::sin(phi(b)));
    }
  }
  // Where the flat point at distance s >= 0 from the axis lands: (along normal, up).
  std::pair<double, double> at(double s) const {
    if (linear_) {
      const double k = f_.angle / dmax_;  // curvature: the tangent turns by k per unit
      if (std::fabs(k * s) < 1e-9) return {s, 0.5 * k * s * s};
      return {std::sin(k * s) / k, (1 - std::cos(k * s)) / k};
    }
    const double u = std::clamp(s / dmax_ * kSteps, 0.0, static_cast<double>(kSteps));
    const int i = std::min(static_cast<int>(u), kSteps - 1);
    const double w = u - i;
    return {x_[i] + w * (x_[i + 1] - x_[i]), z_[i] + w * (z_[i + 1] - z_[i])};
  }

 private:
  static constexpr int kSteps = 4096;
  const FoldSpec& f_;
  double dmax_;
  bool linear_ = false;
  std::vector<double> x_, z_;
};

}  // namespace

void apply_fold(const FoldSpec& f, const std::vector<Vec2>& flat, const std::vector<char>& moving,
                std::vector<Vec3>& positions, const std::vector<Vec2>* extent) {
  const std::vector<Vec2>& reach = extent ? *extent : flat;
  double dmax = 0;
  for (std::size_t i = 0; i < reach.size(); ++i)
    if (moving[i]) dmax = std::max(dmax, std::fabs(dot(reach[i] - f.origin, f.normal)));
  if (dmax <= 0 || f.angle == 0) return;
  // Only the isometric law needs the bend's table (angle_from_drag calls this often).
  const Bend bend(f, f.law == FoldLaw::Isometric ? dmax : 0);
  const Vec3 n{f.normal.x, f.normal.y, 0}, up{0, 0, 1};
  const double power = profile_power(f.arc);
  for (std::size_t i = 0; i < flat.size(); ++i) {
    if (!moving[i]) continue;
    const double r = dot(flat[i] - f.origin, f.normal);
    const double s = std::fabs(r), sign = r < 0 ? -1.0 : 1.0;
    // The sheet there turns by phi in the same sense on both sides of the axis line.
    const double phi = f.angle * profile_with(s / dmax, power, f.rigidity);
    const Vec3 foot{flat[i].x - r * f.normal.x, flat[i].y - r * f.normal.y, f.plane_z};
    // Where the flat vertex lands.
    Vec3 landed;
    if (f.law == FoldLaw::Linear) {
      landed = foot + n * (r * std::cos(phi)) + up * (r * std::sin(phi));
    } else {
      const auto [x, z] = bend.at(s);
      landed = foot + n * (sign * x) + up * (sign * z);
    }
    // Carry an earlier fold's offset along, turned with the sheet about the axis.
    const Vec3 flat3{flat[i].x, flat[i].y, f.plane_z};
    const Vec3 offset = positions[i] - flat3;
    const double on = dot(offset, n), oz = offset.z;
    const Vec3 along = offset - n * on - up * oz;
    const double c = std::cos(phi), sn = std::sin(phi);
    positions[i] = landed + along + n * (on * c - oz * sn) + up * (on * sn + oz * c);
  }
}

std::optional<double> angle_from_drag(const FoldSpec& f, Vec2 at, Vec2 drag, double dmax) {
  const double d_at = dot(at - f.origin, f.normal);
  if (d_at <= 0 || dmax <= 0) return std::nullopt;
  const double wanted = d_at + dot(drag, f.normal);
  if (wanted > d_at) return std::nullopt;
  // Where `at` is seen (its distance from the axis in the front view) after folding by a.
  auto seen = [&](double a) {
    FoldSpec g = f;
    g.angle = a;
    std::vector<Vec2> points{at, f.origin + f.normal * dmax};  // the second sets dmax
    std::vector<char> moving{1, 1};
    std::vector<Vec3> pos{{at.x, at.y, 0}, {points[1].x, points[1].y, 0}};
    g.plane_z = 0;
    apply_fold(g, points, moving, pos);
    return dot(Vec2{pos[0].x, pos[0].y} - f.origin, f.normal);
  };
  // The seen distance shrinks as the angle grows until the point at `at` has turned a
  // half turn; bisect on [0, that angle].
  double lo = 0, hi = M_PI / std::max(fold_profile(d_at / dmax, f.arc, f.rigidity), 1e-9);
  if (seen(hi) > wanted) return hi;  // as far as a fold can show
  for (int i = 0; i < 80; ++i) {
    const double mid = 0.5 * (lo + hi);
    (seen(mid) > wanted ? lo : hi) = mid;
  }
  return 0.5 * (lo + hi);
}

}  // namespace orchid

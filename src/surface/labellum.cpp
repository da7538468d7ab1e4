// Labellum from its profile (orchid paper section 3.4); see labellum.h for the readings.
#include "surface/labellum.h"

#include <algorithm>
#include <cmath>
#include <utility>

#include "geometry/polyline.h"
#include "surface/bspline.h"

namespace orchid {
namespace {

constexpr double kOpening = 40 * M_PI / 180;  // how far each isoline runs on behind the profile (depth 1)
constexpr std::size_t kRows = 16, kColumns = 13;
constexpr std::size_t kMinSteps = 30;       // the paper's 30 x 30 vertices, with no ripple
constexpr std::size_t kSamplesPerWave = 8;  // along t
constexpr std::size_t kRowsPerWave = 2;     // along s

// The control net of open ellipses through the profile's halves (Fig. 3 b).
BSplineSurface isoline_net(const std::vector<Vec2>& profile, double depth) {
  const std::size_t low = static_cast<std::size_t>(
      std::min_element(profile.begin(), profile.end(), [](Vec2 a, Vec2 b) { return a.y < b.y; }) - profile.begin());
  std::vector<Vec2> left(profile.begin(), profile.begin() + static_cast<std::ptrdiff_t>(low) + 1);
  std::reverse(left.begin(), left.end());
  std::vector<Vec2> right(profile.begin() + static_cast<std::ptrdiff_t>(low), profile.end());
  if (left.size() < 2) left = {profile[low], profile[low]};
  if (right.size() < 2) right = {profile[low], profile[low]};
  const double ymin = profile[low].y;
  const double opening = kOpening * depth;  // a flat lip has nothing behind its profile
  std::vector<Vec3> net;
  for (std::size_t r = 0; r < kRows; ++r) {
    // Rows crowd toward the rim: s = 1 - (1 - i)^1.5.
    const double s = 1 - std::pow(1 - static_cast<double>(r) / (kRows - 1), 1.5);
    const Vec2 l = point_at_fraction(left, s), rt = point_at_fraction(right, s);
    const Vec2 centre = (l + rt) * 0.5;
    const double half_width = 0.5 * distance(l, rt);
    const Vec2 across = half_width > 0 ? (rt - l) * (0.5 / half_width) : Vec2{1, 0};
    const double bulge = depth * 0.5 * (centre.y - ymin);  // half the minor axis, h / 2 at depth 1
    for (std::size_t c = 0; c < kColumns; ++c) {
      // From behind the left point, round the front, to behind the right one.
      const double theta = M_PI + opening - (M_PI + 2 * opening) * static_cast<double>(c) / (kColumns - 1);
      const Vec2 p = centre + across * (half_width * std::cos(theta));
      net.push_back({p.x, p.y, bulge * std::sin(theta)});
    }
  }
  return BSplineSurface(kRows, kColumns, std::move(net)).natural();
}

// The s of row j of n: v = x (1.5 - 0.5 x), steps three times as long at the pole as at the rim.
double row_parameter(std::size_t j, std::size_t n) {
  const double x = static_cast<double>(j) / static_cast<double>(n);
  return j == n ? 1.0 : x * (1.5 - 0.5 * x);
}

// The tessellated surface with each vertex's partial derivatives (zero at the pole).
struct Tessellation {
  Mesh3 mesh;
  std::vector<std::pair<Vec3, Vec3>> derivatives;
};

// The pole's normal: its fan's faces summed, then turned toward the face it is farthest
// from until it agrees with each (the pole is a cone's tip, whose faces may span most of
// a hemisphere; their sum alone can miss the steepest of them once the lip ripples).
void set_pole_normal(Mesh3& m, std::size_t fan) {
  std::vector<Vec3> faces;
  Vec3 sum{0, 0, 0};
  for (std::size_t i = 0; i < fan; ++i) {
    const Triangle& t = m.triangles[i];
    const Vec3 f = cross(m.positions[t[1]] - m.positions[t[0]], m.positions[t[2]] - m.positions[t[0]]);
    sum = sum + f;
    if (length(f) > 0) faces.push_back(normalized(f));
  }
  Vec3 n = length(sum) > 0 ? normalized(sum) : Vec3{0, 0, 1};
  for (int step = 0; step < 64 && !faces.empty(); ++step) {
    const Vec3 worst = *std::min_element(faces.begin(), faces.end(), [&](Vec3 a, Vec3 b) { return dot(a, n) < dot(b, n); });
    if (dot(worst, n) > 0.05) break;
    n = normalized(n + worst * 0.25);
  }
  m.normals[0] = n;
}

// The pole (vertex 0), then rows 1..rows of columns + 1 vertices; the pole's fan and two
// triangles a cell, counter-clockwise seen from the side the normals face.
Tessellation tessellate(const BSplineSurface& surface, LabellumGrid grid) {
  Tessellation out;
  Mesh3& m = out.mesh;
  m.positions.push_back(surface.point(0.5, 0));
  m.normals.push_back({0, 0, 0});
  m.uvs.push_back({0.5, 0});
  out.derivatives.push_back({});
  for (std::size_t j = 1; j <= grid.rows; ++j)
    for (std::size_t i = 0; i <= grid.columns; ++i) {
      const double u = static_cast<double>(i) / static_cast<double>(grid.columns), v = row_parameter(j, grid.rows);
      m.positions.push_back(surface.point(u, v));
      m.normals.push_back(surface.normal(u, v));
      m.uvs.push_back({u, v});
      out.derivatives.push_back(surface.derivatives(u, v));
    }
  const auto w = static_cast<std::uint32_t>(grid.columns + 1);
  auto at = [w](std::size_t row, std::size_t i) { return static_cast<std::uint32_t>(1 + (row - 1) * w + i); };
  for (std::size_t i = 0; i < grid.columns; ++i)
    m.triangles.push_back({0, at(1, i + 1), at(1, i)});  // a cell's a, d, c with a = b at the pole
  for (std::size_t j = 1; j < grid.rows; ++j)
    for (std::size_t i = 0; i < grid.columns; ++i) {
      const std::uint32_t a = at(j, i), b = at(j, i + 1), c = at(j + 1, i), d = at(j + 1, i + 1);
      // (u right, v along) with normal u x v: counter-clockwise a, b, d then a, d, c.
      m.triangles.push_back({a, b, d});
      m.triangles.push_back({a, d, c});
    }
  set_pole_normal(m, grid.columns);
  return out;
}

// The ripple's growth from the pole (s = 0) to the rim (s = 1): the paper's s, faded in
// over s < kFade by a smoothstep (g / s -> 0 at the pole, g = s from kFade on, C1). Every
// wave meets at the pole: at the paper's s the waves keep their steepness all the way
// in, pleating the pole's fan of faces into directions that no one normal agrees with.
constexpr double kFade = 0.25;
std::pair<double, double> growth(double s) {
  if (s >= kFade) return {s, 1};
  const double x = s / kFade, step = x * x * (3 - 2 * x), dstep = 6 * x * (1 - x) / kFade;
  return {s * step, step + s * dstep};
}

// Displaces every vertex along its normal by rho(s, t) = g(s) hmax sin(n 2 pi t) sin(pi
// t) (orchid paper section 3.4; g is s but near the pole). The normals are the
// displaced surface's, S_u + rho_u n crossed with S_v + rho_v n (the terms in rho times
// the normal's own change left out: the ripple is small against the lip's curvature):
// unlike face normals summed, they lie between the chords on either side of a vertex
// however steep the waves, so they agree with the triangles' winding.
void ripple(Tessellation& tess, double height, int count, std::size_t fan) {
  Mesh3& m = tess.mesh;
  const double k = 2 * M_PI * count;
  for (std::size_t i = 1; i < m.positions.size(); ++i) {
    const double t = m.uvs[i].x;
    const auto [g, dg] = growth(m.uvs[i].y);
    const double wave = std::sin(k * t) * std::sin(M_PI * t);
    const double wave_t = k * std::cos(k * t) * std::sin(M_PI * t) + M_PI * std::sin(k * t) * std::cos(M_PI * t);
    const Vec3 normal = m.normals[i];
    const auto [su, sv] = tess.derivatives[i];
    m.positions[i] = m.positions[i] + normal * (g * height * wave);
    const Vec3 rippled = cross(su + normal * (g * height * wave_t), sv + normal * (dg * height * wave));
    if (length(rippled) > 0) m.normals[i] = normalized(rippled);
  }
  set_pole_normal(m, fan);
}

}  // namespace

LabellumGrid labellum_grid(int ripple_count) {
  if (ripple_count <= 0) return {};
  const auto n = static_cast<std::size_t>(ripple_count);
  const std::size_t wave = kSamplesPerWave * n;
  return {wave * ((kMinSteps + wave - 1) / wave), std::max(kMinSteps, kRowsPerWave * n)};
}

std::size_t labellum_triangles(int ripple_count) {
  const LabellumGrid g = labellum_grid(ripple_count);
  return g.columns * (2 * g.rows - 1);
}

Mesh3 build_labellum(const std::vector<Vec2>& profile, double ripple_height, int ripple_count, double depth) {
  const LabellumGrid grid = labellum_grid(ripple_count);
  Tessellation tess = tessellate(isoline_net(profile, std::clamp(depth, 0.0, 1.0)), grid);
  if (ripple_height > 0 && ripple_count > 0) ripple(tess, ripple_height, ripple_count, grid.columns);
  return std::move(tess.mesh);
}

}  // namespace orchid

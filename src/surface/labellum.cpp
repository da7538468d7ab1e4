// Labellum from its profile (orchid paper section 3.4); see labellum.h for the readings.
#include "surface/labellum.h"

#include <algorithm>
#include <cmath>

#include "geometry/mesh_normals.h"
#include "geometry/polyline.h"
#include "surface/bspline.h"

namespace orchid {
namespace {

constexpr double kOpening = 40 * M_PI / 180;  // how far each isoline runs on behind the profile
constexpr std::size_t kRows = 16, kColumns = 13;

}  // namespace

Mesh3 build_labellum(const std::vector<Vec2>& profile, double ripple_height, int ripple_count, std::size_t resolution) {
  const std::size_t low = static_cast<std::size_t>(
      std::min_element(profile.begin(), profile.end(), [](Vec2 a, Vec2 b) { return a.y < b.y; }) - profile.begin());
  std::vector<Vec2> left(profile.begin(), profile.begin() + static_cast<std::ptrdiff_t>(low) + 1);
  std::reverse(left.begin(), left.end());
  std::vector<Vec2> right(profile.begin() + static_cast<std::ptrdiff_t>(low), profile.end());
  if (left.size() < 2) left = {profile[low], profile[low]};
  if (right.size() < 2) right = {profile[low], profile[low]};
  double ymin = INFINITY, ymax = -INFINITY;
  for (Vec2 p : profile) ymin = std::min(ymin, p.y), ymax = std::max(ymax, p.y);

  std::vector<Vec3> net;
  for (std::size_t r = 0; r < kRows; ++r) {
    // Rows crowd toward the rim: s = 1 - (1 - i)^1.5.
    const double s = 1 - std::pow(1 - static_cast<double>(r) / (kRows - 1), 1.5);
    const Vec2 l = point_at_fraction(left, s), rt = point_at_fraction(right, s);
    const Vec2 centre = (l + rt) * 0.5;
    const double half_width = 0.5 * distance(l, rt);
    const Vec2 across = half_width > 0 ? (rt - l) * (0.5 / half_width) : Vec2{1, 0};
    const double depth = 0.5 * (centre.y - ymin);  // half the minor axis, h / 2
    for (std::size_t c = 0; c < kColumns; ++c) {
      // From behind the left point, round the front, to behind the right one.
      const double theta = M_PI + kOpening - (M_PI + 2 * kOpening) * static_cast<double>(c) / (kColumns - 1);
      const Vec2 p = centre + across * (half_width * std::cos(theta));
      net.push_back({p.x, p.y, depth * std::sin(theta)});
    }
  }
  Mesh3 mesh = BSplineSurface(kRows, kColumns, net).clamped().tessellate(resolution, resolution);
  if (ripple_height > 0 && ripple_count > 0) {
    for (std::size_t i = 0; i < mesh.positions.size(); ++i) {
      const double t = mesh.uvs[i].x, s = mesh.uvs[i].y;
      const double rho = s * ripple_height * std::sin(ripple_count * 2 * M_PI * t) * std::sin(0.5 * 2 * M_PI * t);
      mesh.positions[i] = mesh.positions[i] + mesh.normals[i] * rho;
    }
    recompute_normals(mesh);  // of the rippled surface, from its faces
  }
  return mesh;
}

}  // namespace orchid

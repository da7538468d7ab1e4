// Automatic framing: every vertex is fitted in perspective, with a margin.
#include "render/camera.h"

#include <algorithm>
#include <cmath>

namespace orchid {

const char* view_name(View view) {
  switch (view) {
    case View::Front: return "front";
    case View::ThreeQuarter: return "three-quarter";
    case View::Side: return "side";
    case View::Top: return "top";
  }
  return "front";
}

std::optional<View> parse_view(const std::string& text) {
  for (View v : {View::Front, View::ThreeQuarter, View::Side, View::Top})
    if (text == view_name(v)) return v;
  return std::nullopt;
}

namespace {

Vec3 direction(View view) {
  const double deg = M_PI / 180;
  switch (view) {
    case View::Front: return {0, 0, 1};
    // From the viewer's right and above: the view that shows folds toward the viewer.
    case View::ThreeQuarter: return {std::sin(35 * deg) * std::cos(25 * deg), std::sin(25 * deg), std::cos(35 * deg) * std::cos(25 * deg)};
    // From the viewer's right, a little above and in front, for the same reason.
    case View::Side: return {std::cos(10 * deg) * std::cos(8 * deg), std::sin(8 * deg), std::sin(10 * deg)};
    // From above, tipped 10 degrees toward the viewer: a flat flower seen exactly
    // edge-on would vanish.
    case View::Top: return {0, std::cos(10 * deg), std::sin(10 * deg)};
  }
  return {0, 0, 1};
}

}  // namespace

Camera frame_flower(const Flower& flower, View view, double aspect) {
  const double scale = metres_per_unit(flower.units);
  Vec3 lo{INFINITY, INFINITY, INFINITY}, hi{-INFINITY, -INFINITY, -INFINITY};
  for (const Part& part : flower.parts)
    for (const Vec3& p : part.mesh.positions) {
      lo = {std::min(lo.x, p.x * scale), std::min(lo.y, p.y * scale), std::min(lo.z, p.z * scale)};
      hi = {std::max(hi.x, p.x * scale), std::max(hi.y, p.y * scale), std::max(hi.z, p.z * scale)};
    }
  Camera camera;
  if (!(lo.x <= hi.x)) lo = hi = {0, 0, 0};
  camera.center = (lo + hi) * 0.5;
  camera.radius = std::max(length(hi - lo) * 0.5, 1e-4);
  camera.sky = view == View::Top ? Vec3{0, 0, -1} : Vec3{0, 1, 0};  // looking down, "up" is the back

  // The camera's frame: toward the camera, right and up in the image.
  const Vec3 toward = direction(view);
  const Vec3 right = normalized(cross(camera.sky, toward));
  const Vec3 up = cross(toward, right);
  // Fit every vertex: at distance d along `toward`, a vertex that stands `f` toward the
  // camera and `r`, `u` off axis is in frame when |r| <= (d - f) tan(h/2), and likewise u.
  const double tan_h = std::tan(camera.horizontal_angle_degrees * M_PI / 360), tan_v = tan_h / aspect;
  double distance = camera.radius * 0.01;
  for (const Part& part : flower.parts)
    for (const Vec3& q : part.mesh.positions) {
      const Vec3 p = q * scale - camera.center;
      const double f = dot(p, toward);
      distance = std::max({distance, f + std::fabs(dot(p, right)) / tan_h, f + std::fabs(dot(p, up)) / tan_v});
    }
  // A margin of a tenth of the frame on every side.
  distance *= 1.12;
  camera.location = camera.center + toward * distance;
  camera.look_at = camera.center;
  return camera;
}

}  // namespace orchid

// An automatic camera (and lights) that frame the whole flower, for each named view.
#pragma once

#include <optional>
#include <string>

#include "flower/flower.h"
#include "geometry/vec.h"

namespace orchid {

enum class View { Front, ThreeQuarter, Side, Top };
const char* view_name(View view);
// "front", "three-quarter", "side", "top"; nullopt for anything else.
std::optional<View> parse_view(const std::string& text);

// In glTF coordinates: metres, right-handed, +Y up, the front of the flower facing +Z.
struct Camera {
  Vec3 location, look_at, sky;
  double horizontal_angle_degrees = 30;  // field of view across the image
  Vec3 center;                           // of the flower's bounding box
  double radius = 0;                     // half the bounding box's diagonal: a scale for lights
};

// Looks at the centre of the flower's bounding box from the view's direction, just far
// enough that every vertex is in frame with a margin (a perspective fit of the vertices
// themselves, so a flat flower fills the frame in every view).
// `aspect` is width / height.
Camera frame_flower(const Flower& flower, View view, double aspect);

}  // namespace orchid

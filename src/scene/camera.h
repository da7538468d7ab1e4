// An automatic camera that frames the whole flower, for each named view; the POV-Ray
// scene places its lights by it (DESIGN.md section 4).
#pragma once

#include <string>

#include "flower/flower.h"
#include "geometry/vec.h"
#include "scene/view.h"

namespace orchid {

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

// A part's identity and look, from its component.
#include "flower/new_part.h"

namespace orchid {

Color default_color(ComponentKind kind) {
  // Linear RGB of pale tepal colours, and off-white paper for a plain cutout.
  switch (kind) {
    case ComponentKind::Sepal: return {0.87, 0.74, 0.82};
    case ComponentKind::Petal: return {0.90, 0.78, 0.86};
    case ComponentKind::Labellum: return {0.70, 0.20, 0.40};
    case ComponentKind::Column: return {0.92, 0.90, 0.80};
    case ComponentKind::Cutout: return {0.90, 0.88, 0.83};
  }
  return {1, 1, 1};
}

Part new_part(const Component& c, SurfaceKind surface) {
  Part part;
  part.id = c.id;
  part.kind = c.kind;
  part.surface = surface;
  part.layer = c.layer;
  part.material = c.material;
  if (!c.material.color_given) part.material.color = default_color(c.kind);
  return part;
}

}  // namespace orchid

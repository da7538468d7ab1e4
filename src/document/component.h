// A component of the document (DESIGN.md section 3): one part of the flower, drawn as
// strokes on the canvas, with its kind, surface, layer and material.
#pragma once

#include <cstddef>
#include <optional>
#include <string>
#include <vector>

#include "document/color.h"
#include "document/modifier.h"
#include "document/stroke.h"

namespace orchid {

// Whether `s` is a valid component id, [A-Za-z0-9_-]{1,format::kMaxIdChars} (copies' ids too).
bool is_component_id(const std::string& s);

enum class ComponentKind { Sepal, Petal, Labellum, Column, Cutout };
const char* kind_name(ComponentKind kind);
// Onion-skin layer by kind: sepals behind petals behind labellum and column
// (sculpture paper section 8.2).
int default_layer(ComponentKind kind);

struct Material {
  Color color;
  bool color_given = false;
};

// How a component's surface is made.
enum class SurfaceKind {
  Cutout,       // a paper cutout from an `outline` (sculpture paper section 6)
  ThreeStroke,  // a B-spline petal or sepal from `axis`, `left`, `right` (orchid paper 3.3)
  Profile,      // a labellum from one `profile` stroke, with a rippled lip (orchid paper 3.4)
  Inflated,     // a column: a closed body inflated from an `outline` (Teddy's chordal axis)
};

struct Component {
  std::string id;
  ComponentKind kind = ComponentKind::Cutout;
  SurfaceKind surface = SurfaceKind::Cutout;
  Stroke outline;
  Stroke axis, left, right;  // ThreeStroke
  std::vector<Modifier> modifiers;
  Stroke profile;            // Profile
  double ripple_height = 0;  // the lip's ripple, document units
  int ripple_count = 0;
  double depth = 1;          // 1: a pouch as deep as it is tall, 0: a flat lip (DESIGN.md section 3)
  std::optional<double> detail;  // outline and interior spacing, document units
  std::size_t detail_offset = 0;
  int layer = 0;
  bool snap = true;
  Material material;
  std::size_t offset = 0;  // of the component's object
};

}  // namespace orchid

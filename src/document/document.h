// The orchid document (DESIGN.md section 3, format "orchid/1"): components drawn as
// strokes on a canvas, and the operations that sculpt and pose them. Plain data, in
// document units and canvas coordinates (x right, y up, the viewer on +z).
#pragma once

#include <array>
#include <cstddef>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "document/source.h"
#include "geometry/vec.h"

namespace orchid {

enum class Units { Millimetres, Centimetres, Metres, Pixels };

// Metres per document unit (pixels are 96 to the inch).
double metres_per_unit(Units units);
const char* units_name(Units units);

enum class ComponentKind { Sepal, Petal, Labellum, Column, Cutout };
const char* kind_name(ComponentKind kind);
// Onion-skin layer by kind: sepals behind petals behind labellum and column
// (sculpture paper section 8.2).
int default_layer(ComponentKind kind);

// A stroke as drawn, with the byte offset of each point in the source, for messages.
struct Stroke {
  std::vector<Vec2> points;
  std::vector<std::size_t> point_offsets;
  std::size_t offset = 0;  // of the stroke's array
};

// Linear RGB in [0, 1].
struct Color {
  double r = 1, g = 1, b = 1;
};

struct Material {
  Color color;
  bool color_given = false;
};

// How a component's surface is made.
enum class SurfaceKind {
  Cutout,  // a paper cutout from an `outline` (sculpture paper section 6)
};

struct Component {
  std::string id;
  ComponentKind kind = ComponentKind::Cutout;
  SurfaceKind surface = SurfaceKind::Cutout;
  Stroke outline;
  std::optional<double> detail;  // outline and interior spacing, document units
  std::size_t detail_offset = 0;
  int layer = 0;
  bool snap = true;
  Material material;
  std::size_t offset = 0;  // of the component's object
};

struct Document {
  std::shared_ptr<const SourceFile> source;  // the file it was read from, for messages
  std::string name;
  Units units = Units::Millimetres;
  Vec2 head{0, 0};
  std::vector<Component> components;

  // A BadInput problem at a byte offset of the document's file.
  void problem(Problems& problems, std::size_t offset, const std::string& component, std::string message) const {
    problems.at(*source, offset, component, std::move(message));
  }
};

}  // namespace orchid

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

#include "base/problems.h"
#include "geometry/vec.h"

namespace orchid {

enum class Units { Millimetres, Centimetres, Metres, Pixels };

// Metres per document unit (pixels are 96 to the inch).
double metres_per_unit(Units units);
const char* units_name(Units units);

// Whether `s` is a valid component id, [A-Za-z0-9_-]{1,64} (copies' ids too).
bool is_component_id(const std::string& s);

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
  Cutout,       // a paper cutout from an `outline` (sculpture paper section 6)
  ThreeStroke,  // a B-spline petal or sepal from `axis`, `left`, `right` (orchid paper 3.3)
  Profile,      // a labellum from one `profile` stroke, with a rippled lip (orchid paper 3.4)
  Inflated,     // a column: a closed body inflated from an `outline` (Teddy's chordal axis)
};

// A modifier stroke of a three-stroke part (orchid paper section 3.3, Fig. 2 right).
struct Modifier {
  enum class Kind {
    Across,  // `curve`: [x, dz] with x from -1 (left edge) to 1 (right edge), at `at` along the axis
    Along,   // `along`: [t, dz] with t from 0 (base) to 1 (tip)
  } kind = Kind::Across;
  double at = 0.5;
  std::vector<Vec2> curve;
  std::size_t offset = 0;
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
  std::optional<double> detail;  // outline and interior spacing, document units
  std::size_t detail_offset = 0;
  int layer = 0;
  bool snap = true;
  Material material;
  std::size_t offset = 0;  // of the component's object
};

enum class FoldLaw {
  Linear,     // Eq. 1 of the sculpture paper: each vertex turns by angle * d / dmax
  Isometric,  // a cylindrical bend with the same angles, keeping lengths along the sheet
};

// An operation (DESIGN.md section 3): a fold or crease shapes a part's flat layout; a
// rotate, mirror or arrange poses parts about the head (sculpture paper section 8).
// Coordinates are those of the sketch as drawn. Each remembers its file (the document
// or an --ops file) and places, for messages.
struct Operation {
  enum class Kind { Fold, Crease, Rotate, Mirror, Arrange } kind = Kind::Fold;
  std::shared_ptr<const SourceFile> source;
  std::size_t offset = 0;
  std::string component;
  std::size_t component_offset = 0;
  // fold
  Vec2 at;
  std::size_t at_offset = 0;
  std::optional<double> angle;  // degrees, positive toward the viewer (also crease)
  std::size_t angle_offset = 0;
  std::optional<Vec2> drag;     // instead of angle: a drag of `at` across the axis (section 7.2)
  std::size_t drag_offset = 0;
  double arc = 0.5;             // 0.5 gives Eq. 1; lower folds later, higher rounder (section 6.5)
  double rigidity = 0;          // 0 gives Eq. 1; 1 turns every vertex by the angle (cardboard)
  FoldLaw law = FoldLaw::Linear;
  // crease
  std::vector<Vec2> line;
  std::size_t line_offset = 0;
  Vec2 side;
  std::size_t side_offset = 0;
  // rotate: yaw and pitch (degrees), or a trackball drag from one canvas point to another
  double yaw = 0, pitch = 0;
  std::optional<std::array<Vec2, 2>> trackball;
  std::size_t trackball_offset = 0;
  // mirror: the copy's id
  std::string as;
  std::size_t as_offset = 0;
  // arrange: `component` is the sketched sepal, `petal` the sketched petal; the lateral
  // sepals and the petals stand these many degrees from the dorsal sepal
  std::string petal;
  std::size_t petal_offset = 0;
  double sepal_angle = 125, petal_angle = 80;

  bool shapes() const { return kind == Kind::Fold || kind == Kind::Crease; }

  void problem(Problems& problems, std::size_t at_byte, std::string message) const {
    problems.at(*source, at_byte, component, std::move(message));
  }
};

struct Document {
  std::shared_ptr<const SourceFile> source;  // the file it was read from, for messages
  std::string name;
  Units units = Units::Millimetres;
  Vec2 head{0, 0};
  std::vector<Component> components;
  std::vector<Operation> operations;  // the document's own; --ops files come after

  // A BadInput problem at a byte offset of the document's file.
  void problem(Problems& problems, std::size_t offset, const std::string& component, std::string message) const {
    problems.at(*source, offset, component, std::move(message));
  }
};

}  // namespace orchid

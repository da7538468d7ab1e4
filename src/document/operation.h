// An operation (DESIGN.md section 3): a fold or crease shapes a part's flat layout; a
// rotate, mirror or arrange poses parts about the head (sculpture paper section 8).
// Coordinates are those of the sketch as drawn. Each remembers its file (the document
// or an --ops file) and places, for messages.
#pragma once

#include <array>
#include <cstddef>
#include <memory>
#include <optional>
#include <string>
#include <utility>
#include <variant>
#include <vector>

#include "document/fold_law.h"
#include "base/problems.h"
#include "geometry/vec.h"

namespace orchid {

// A fold of the foldable area under `at` (sculpture paper sections 6.4, 6.5 and 7.2).
struct FoldOp {
  Vec2 at;
  std::size_t at_offset = 0;
  std::optional<double> angle;  // degrees, positive toward the viewer
  std::optional<Vec2> drag;     // instead of angle: a drag of `at` across the axis (section 7.2)
  std::size_t drag_offset = 0;
  double arc = 0.5;     // 0.5 gives Eq. 1; lower folds later, higher rounder (section 6.5)
  double rigidity = 0;  // 0 gives Eq. 1; 1 turns every vertex by the angle (cardboard)
  FoldLaw law = FoldLaw::Linear;
};

// A crease (sculpture paper section 9): the straight `line` (2 distinct points) cuts the
// part in two and the piece holding `side` turns about it as a hinge.
struct CreaseOp {
  std::vector<Vec2> line;
  std::size_t line_offset = 0;
  Vec2 side;
  std::size_t side_offset = 0;
  double angle = 0;  // degrees, positive toward the viewer
};

// A rotation about the head: yaw and pitch (degrees), or a trackball drag from one
// canvas point to another.
struct RotateOp {
  double yaw = 0, pitch = 0;
  std::optional<std::array<Vec2, 2>> trackball;
};

// A mirrored copy of the component, under the id `as`.
struct MirrorOp {
  std::string as;
  std::size_t as_offset = 0;
};

// The sepals and petals set round the head: the operation's `component` is the sketched
// sepal, `petal` the sketched petal; the lateral sepals and the petals stand these many
// degrees from the dorsal sepal.
struct ArrangeOp {
  std::string petal;
  std::size_t petal_offset = 0;
  double sepal_angle = 125, petal_angle = 80;
};

struct Operation {
  std::shared_ptr<const SourceFile> source;
  std::size_t offset = 0;
  std::string component;
  std::size_t component_offset = 0;
  std::variant<FoldOp, CreaseOp, RotateOp, MirrorOp, ArrangeOp> action;

  // Whether it shapes a part's flat layout (a fold or a crease) rather than posing it.
  bool shapes() const { return std::holds_alternative<FoldOp>(action) || std::holds_alternative<CreaseOp>(action); }

  // A BadInput problem at a byte offset of the operation's file, in its component.
  void problem(Problems& problems, std::size_t at_byte, std::string message) const {
    problems.at(*source, at_byte, component, std::move(message));
  }
};

}  // namespace orchid

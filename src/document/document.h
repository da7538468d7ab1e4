// The orchid document (DESIGN.md section 3, format "orchid/1"): components drawn as
// strokes on a canvas, and the operations that sculpt and pose them. Plain data, in
// document units and canvas coordinates (x right, y up, the viewer on +z).
#pragma once

#include <cstddef>
#include <memory>
#include <string>
#include <utility>
#include <vector>

#include "document/component.h"
#include "document/operation.h"
#include "base/problems.h"
#include "document/units.h"
#include "geometry/vec.h"

namespace orchid {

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

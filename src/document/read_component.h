// Reading one component of an "orchid/1" document (DESIGN.md section 3): its id and
// kind, the strokes of its surface (an outline, three strokes with modifiers, or a
// labellum's profile) and its detail, layer, snap and material.
#pragma once

#include <cstddef>
#include <optional>

#include "document/component.h"
#include "document/field_reader.h"
#include "document/json_tree.h"

namespace orchid {

// Reads `v`, the component at `index` of "components". Every problem is in the
// component (by its id, or "components[INDEX]" until it has one); nullopt if there
// was any.
std::optional<Component> read_component(FieldReader& r, const JsonValue& v, std::size_t index);

// The "modifiers" `modifiers` (when not nullptr) of `c`, whose surface is known: a list
// of {"across", "curve"} and {"along"} objects, for three-stroke parts only. Also what
// the SVG reader reads data-orchid-modifiers with.
void read_modifiers(FieldReader& r, const JsonValue* modifiers, Component& c);

}  // namespace orchid

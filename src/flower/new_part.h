// A part's identity and look, whatever its surface: the component's id, kind, layer and
// material, its colour the kind's default unless the document gives one.
#pragma once

#include "document/component.h"
#include "sculpt/part.h"

namespace orchid {

// The colour a component of `kind` has when the document gives it none (linear RGB).
Color default_color(ComponentKind kind);

// A part of `c` with no surface yet, of the `surface` kind it will be built as.
Part new_part(const Component& c, SurfaceKind surface);

}  // namespace orchid

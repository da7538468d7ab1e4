// An orchid/1 document written as an Inkscape-ready SVG (DESIGN.md section 3, "SVG
// input"; `orchidc convert doc.json -o drawing.svg`), for refining a drawing in
// Inkscape and reading it back with document/read_svg.h: reading it gives the same
// Document.
//
// The coordinate rule the SVG reader uses is canvas = (s x, -s y) for a user-space
// point (x, y), s the document units per user unit (width over the viewBox's width).
// This writer makes s = 1: user coordinates are (x, -y) in document units, the viewBox
// is the drawing's box with a margin, and the root's width and height are the
// viewBox's in the document's units ("m" documents: in cm, since Inkscape has no metre
// page; data-orchid-units says "m").
//
// Layout: the root carries data-orchid-units, data-orchid-head ("X Y", on the canvas)
// and data-orchid-name; an Inkscape layer (inkscape:groupmode="layer") for each run of
// components of one kind, labelled sepals, petals, labellum, column or cutouts, in the
// document's order (so that reading keeps the components' order, and the glTF's);
// each component a <g id="ID" data-orchid-kind data-orchid-layer data-orchid-snap
// [data-orchid-detail] [data-orchid-color] [data-orchid-ripple-height
// data-orchid-ripple-count] [data-orchid-depth] [data-orchid-modifiers]> holding its
// strokes as <path data-orchid-stroke="outline|axis|left|right|profile">, an outline
// closed with Z; data-orchid-modifiers is the JSON of the document's "modifiers",
// in single quotes; the operations in <metadata> as an orchid-ops/1 document in a
// CDATA section (Inkscape keeps it as it is).
#pragma once

#include <string>

#include "document/document.h"

namespace orchid {

std::string write_document_svg(const Document& doc);

}  // namespace orchid

// The work budget (DESIGN.md section 5): every limit on what one input file, one part
// and one whole command may ask for, in one place, so that a hostile or mistaken input
// costs bounded time and memory and is refused up front, naming the number and the
// limit. The readers' structs (document/read_limits.h, document/json_tree.h,
// flower/flower.h BuildLimits) take their defaults from here, and so does the JSON
// Schema; the README's budget table states them with the worst case each admits
// (scripts/measure-budgets measures it).
//
// Budgets admit at least ten times the largest bundled sample (samples/, measured: the
// largest file is 4994 bytes, the most outline points after resampling 619 over a
// document and 254 in one part, the most triangles 17940 over a document, cattleya's, the most
// operations 10, phalaenopsis with its --ops file), so no real flower meets them.
#pragma once

#include <cstddef>

namespace orchid::budget {

// --- one input file ---
inline constexpr std::size_t kFileBytes = 2u << 20;          // 2 MiB, any input file
inline constexpr std::size_t kJsonDepth = 64;                // nesting of arrays and objects
inline constexpr std::size_t kJsonValues = 250'000;          // numbers, strings, arrays... in one file
inline constexpr std::size_t kStrokePoints = 50'000;         // points of one stroke, as read
inline constexpr std::size_t kComponents = 256;              // components of one document
// An SVG drawing (document/read_svg.h): its elements, their nesting, and the points its
// strokes are flattened into, all strokes together (one stroke keeps to kStrokePoints).
inline constexpr std::size_t kSvgElements = 100'000;
inline constexpr std::size_t kSvgDepth = 256;
inline constexpr std::size_t kSvgPoints = 250'000;

// --- one part (a component, before copies) ---
// (Looser than the command's budget, which bounds a part too; kept for their messages.)
inline constexpr double kPartOutlinePoints = 2'000'000;      // on its outline, after resampling
inline constexpr double kPartSurfacePoints = 4'000'000;      // interior lattice points
// A default detail puts at most this many points on an outline: the default, the
// perimeter / 96 or the root of the area / 12, is finer for a sliver of no area.
inline constexpr double kDefaultOutlinePoints = 1024;
// A three-stroke part's curves take as many spans as its strokes' detail needs to
// follow them (surface/petal_rows.h), at most this many, and its mesh as many rows along
// its axis, at most kPetalMeshRows, 30 steps across: at most 2 * 30 * 1023 = 61380
// triangles (surface/petal.h, petal_triangles, counts them exactly). A profile
// labellum's grid follows its ripple count (surface/labellum.h, labellum_triangles:
// 1770 to 130560 triangles).
inline constexpr std::size_t kPetalSpans = 256;
inline constexpr std::size_t kPetalMeshRows = 1024;
// The lines one part's folds and creases turn about become rows of its mesh's edges
// (cutout/hinge_cut.h), cut where they cross one another: each fold is one segment and
// a crease its line's, at most this many a part (8 curved creases of the most points).
inline constexpr std::size_t kPartHingeSegments = 2048;
// Past this many crossings of hinges with one another the part is meshed without its
// hinges as edges (as when the triangulation refuses them), so that the cost stays
// bounded: a fold then stretches the row of triangles across its hinge.
inline constexpr std::size_t kPartHingeCrossings = 4096;

// --- one whole command (the document, every --ops file, every file they name) ---
inline constexpr std::size_t kCommandBytes = 4u << 20;       // 4 MiB, all input files together
inline constexpr double kCommandPoints = 50'000;             // outline points after resampling, all parts
inline constexpr double kCommandTriangles = 1'000'000;       // built, copied, folded and posed, all parts
inline constexpr std::size_t kCommandOperations = 10'000;    // the document's and every --ops file's

}  // namespace orchid::budget

// The limits of the orchid/1 and orchid-ops/1 formats: what the reader refuses past,
// and what `orchidc schema` states (schema.json names each as "@NAME@" and schema.cpp
// puts these numbers in), so that the schema and the reader cannot disagree
// (DESIGN.md section 4: "the JSON Schemas ... with the reader's own limits").
// tests/schema_test.sh checks that ajv and the reader agree at each of them.
#pragma once

#include <cstddef>
#include <string_view>

namespace orchid::format {

// "name": 1 to this many characters (Unicode code points, as JSON Schema counts).
inline constexpr std::size_t kMaxNameChars = 128;
// An id: 1 to this many of [A-Za-z0-9_-].
inline constexpr std::size_t kMaxIdChars = 64;
// The ids an arrange gives its copies: SEPAL-left, SEPAL-right, PETAL-mirror.
inline constexpr std::string_view kLeftSuffix = "-left", kRightSuffix = "-right", kMirrorSuffix = "-mirror";
inline constexpr std::size_t kMaxArrangeSepalChars = kMaxIdChars - kRightSuffix.size();
inline constexpr std::size_t kMaxArrangePetalChars = kMaxIdChars - kMirrorSuffix.size();
// Onion-skin layers 0 (back) to kMaxLayer (front).
inline constexpr int kMaxLayer = 15;
// A profile labellum's ripple: 0 to this many waves.
inline constexpr int kMaxRippleCount = 64;
// A profile labellum's depth: 0 (a flat lip) to 1 (a pouch as deep as it is tall).
inline constexpr double kMinLabellumDepth = 0, kMaxLabellumDepth = 1;
// Fold and crease angles, rotate's yaw and pitch: at most this many degrees either way.
inline constexpr double kMaxTurnDegrees = 360;
// arrange's "sepals" and "petals": 0 to this many degrees from the dorsal sepal.
inline constexpr double kMaxArrangeDegrees = 180;
// The fewest points of each stroke; a crease line has 2 (straight) or more (a curved crease,
// a polyline), at most kMaxCreaseLinePoints: each point costs every vertex it lifts a segment.
inline constexpr std::size_t kMinThreeStrokePoints = 2;  // axis, left, right
inline constexpr std::size_t kMinProfilePoints = 3;
inline constexpr std::size_t kMinOutlinePoints = 3;  // distinct ones, checked by the flower
inline constexpr std::size_t kMinModifierPoints = 2;
inline constexpr std::size_t kMinCreaseLinePoints = 2;
inline constexpr std::size_t kMaxCreaseLinePoints = 256;
// An outline drawn in several open strokes (document/join_outline.h): at most this many,
// and end gaps up to this fraction of the joined outline's bounding-box diagonal closed.
// 2% is less than one step of an outline's default resampling (its perimeter / 96: for a
// circle 2.3% of the diagonal), so the straight chord that closes a gap is no longer than
// the edges the resampled outline has anyway, and it is about a pen's width where a petal
// is drawn (0.6 mm on a 30 mm petal); a wider gap is more likely an unfinished drawing.
inline constexpr std::size_t kMaxOutlineStrokes = 64;
inline constexpr double kOutlineJoinFraction = 0.02;
// A modifier across the part: its curve's x from the left edge (-1) to the right (+1).
inline constexpr double kAcrossMinX = -1, kAcrossMaxX = 1;
// A modifier along the part: its curve's t from the base (0) to the tip (1).
inline constexpr double kAlongMinT = 0, kAlongMaxT = 1;

}  // namespace orchid::format

// PNG files as chunks, to take out what would make two renders of one scene differ.
#pragma once

#include <string>

namespace orchid {

// Drops the tIME, tEXt, zTXt and iTXt chunks (POV-Ray writes the render date and its
// platform there) and keeps every other chunk as it is. Returns the input unchanged
// when it is not a well-formed PNG.
std::string strip_png_metadata(const std::string& png);

// What makes `png` other than a whole PNG of `width` x `height` pixels, in words ("it
// does not start with the PNG signature", "it ends inside a chunk", ...); empty when it
// is one: the signature, an IHDR first with those dimensions, at least one IDAT, every
// chunk whole with its CRC right, and an IEND. Pixels are not decoded. A render is
// checked so before it is saved, so a broken POV-Ray is never a success.
std::string png_defect(const std::string& png, int width, int height);

}  // namespace orchid

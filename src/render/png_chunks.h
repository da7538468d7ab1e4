// PNG files as chunks, to take out what would make two renders of one scene differ.
#pragma once

#include <string>

namespace orchid {

// Drops the tIME, tEXt, zTXt and iTXt chunks (POV-Ray writes the render date and its
// platform there) and keeps every other chunk as it is. Returns the input unchanged
// when it is not a well-formed PNG.
std::string strip_png_metadata(const std::string& png);

}  // namespace orchid

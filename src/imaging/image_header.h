// Image dimensions checked before any pixel is decoded (DESIGN.md section 5; issue 10:
// a 583 KB PNG declaring 100000 x 100000 pixels made OpenImageIO ask for 120 GB).
#pragma once

#include <cstddef>
#include <optional>
#include <string>

namespace orchid {

// What `orchidc compare` decodes at most. Both images are held as floats, with their
// difference: 4096 x 4096 RGBA is 256 MB an image (README, compare).
struct ImageLimits {
  std::size_t max_file_bytes = std::size_t{256} << 20;
  long long max_side = 16384;             // pixels across and down
  long long max_pixels = 1LL << 24;       // 16.8 million: 4096 x 4096
  long long max_values = 4LL << 24;       // pixels times channels, for images of any format
};

// What a PNG's header (its IHDR chunk) declares.
struct PngHeader {
  long long width = 0, height = 0;
  int channels = 0;  // as decoded: grey 1, grey+alpha 2, RGB 3, RGBA and palette (with tRNS) 4
};

// The header of a PNG, when `bytes` start with the PNG signature: nullopt for any other
// file (OpenImageIO decides what it is, and the module checks its dimensions). `why` says
// what is wrong when the bytes start like a PNG but their IHDR is not one.
std::optional<PngHeader> png_header(const std::string& bytes, std::string& why);

// Why an image of these dimensions is refused ("the image is W x H pixels, more than
// ..."), or "" when it is within `limits`.
std::string image_size_refusal(long long width, long long height, long long channels, const ImageLimits& limits);

}  // namespace orchid

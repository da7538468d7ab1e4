// The PNG header read by hand (PNG specification, sections 5.2 and 11.2.2), so that its
// dimensions are checked before OpenImageIO (and libpng) allocate anything.
#include "imaging/image_header.h"

#include <cstdint>

namespace orchid {
namespace {

std::uint32_t be32(const std::string& b, std::size_t at) {
  return static_cast<std::uint32_t>(static_cast<unsigned char>(b[at])) << 24 |
         static_cast<std::uint32_t>(static_cast<unsigned char>(b[at + 1])) << 16 |
         static_cast<std::uint32_t>(static_cast<unsigned char>(b[at + 2])) << 8 |
         static_cast<std::uint32_t>(static_cast<unsigned char>(b[at + 3]));
}

}  // namespace

std::optional<PngHeader> png_header(const std::string& bytes, std::string& why) {
  static const std::string kSignature("\x89PNG\r\n\x1a\n", 8);
  why.clear();
  if (bytes.compare(0, 8, kSignature) != 0) return std::nullopt;
  // Signature, then the IHDR chunk: length 13, "IHDR", width, height, depth, colour type, ...
  if (bytes.size() < 8 + 8 + 13 || be32(bytes, 8) != 13 || bytes.compare(12, 4, "IHDR") != 0) {
    why = "not a PNG: its first chunk is not a header (IHDR)";
    return std::nullopt;
  }
  PngHeader h;
  h.width = be32(bytes, 16), h.height = be32(bytes, 20);
  switch (static_cast<unsigned char>(bytes[25])) {
    case 0: h.channels = 1; break;
    case 2: h.channels = 3; break;
    case 3: h.channels = 4; break;  // a palette with transparency decodes to RGBA
    case 4: h.channels = 2; break;
    case 6: h.channels = 4; break;
    default: why = "not a PNG: its header has colour type " + std::to_string(static_cast<unsigned char>(bytes[25])); return std::nullopt;
  }
  if (h.width == 0 || h.height == 0 || h.width > 0x7fffffff || h.height > 0x7fffffff) {
    why = "not a PNG: its header says " + std::to_string(h.width) + " x " + std::to_string(h.height) + " pixels";
    return std::nullopt;
  }
  return h;
}

std::string image_size_refusal(long long width, long long height, long long channels, const ImageLimits& limits) {
  const std::string size = "the image is " + std::to_string(width) + " x " + std::to_string(height) + " pixels";
  if (width <= 0 || height <= 0) return size + ": no pixels";
  if (width > limits.max_side || height > limits.max_side)
    return size + ", more than the limit of " + std::to_string(limits.max_side) + " on a side";
  if (width * height > limits.max_pixels)
    return size + ", more than the limit of " + std::to_string(limits.max_pixels) + " pixels";
  if (channels > limits.max_values / (width * height))
    return size + " of " + std::to_string(channels) + " channels, more than the limit of " +
           std::to_string(limits.max_values) + " values";
  return "";
}

}  // namespace orchid

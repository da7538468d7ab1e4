// PNG chunk filtering (PNG specification, section 5: signature, then length, type,
// data, CRC for each chunk). No decoding, so no image library is needed.
#include "render/png_chunks.h"

#include <array>
#include <cstdint>

namespace orchid {
namespace {

std::uint32_t be32(const std::string& s, std::size_t at) {
  const auto byte = [&](std::size_t k) { return static_cast<std::uint32_t>(static_cast<unsigned char>(s[k])); };
  return byte(at) << 24 | byte(at + 1) << 16 | byte(at + 2) << 8 | byte(at + 3);
}

// The CRC of PNG specification annex D, over a chunk's type and data.
std::uint32_t crc32(const std::string& s, std::size_t at, std::size_t n) {
  static const std::array<std::uint32_t, 256> table = [] {
    std::array<std::uint32_t, 256> t{};
    for (std::uint32_t i = 0; i < 256; ++i) {
      std::uint32_t c = i;
      for (int k = 0; k < 8; ++k) c = c & 1 ? 0xedb88320u ^ (c >> 1) : c >> 1;
      t[i] = c;
    }
    return t;
  }();
  std::uint32_t c = 0xffffffffu;
  for (std::size_t i = at; i < at + n; ++i) c = table[(c ^ static_cast<unsigned char>(s[i])) & 0xff] ^ (c >> 8);
  return c ^ 0xffffffffu;
}

}  // namespace

std::string strip_png_metadata(const std::string& png) {
  static const std::string signature("\x89PNG\r\n\x1a\n", 8);
  if (png.compare(0, 8, signature) != 0) return png;
  std::string out = signature;
  std::size_t i = 8;
  while (i + 12 <= png.size()) {
    const std::uint32_t length = be32(png, i);
    if (length > png.size() - i - 12) return png;  // truncated: leave it for the reader to refuse
    const std::string type = png.substr(i + 4, 4);
    if (type != "tIME" && type != "tEXt" && type != "zTXt" && type != "iTXt") out.append(png, i, 12 + length);
    i += 12 + length;
    if (type == "IEND") return out;
  }
  return png;  // no IEND: not a whole PNG
}

std::string png_defect(const std::string& png, int width, int height) {
  if (png.empty()) return "it is empty";
  if (png.compare(0, 8, std::string("\x89PNG\r\n\x1a\n", 8)) != 0) return "it does not start with the PNG signature";
  bool idat = false;
  for (std::size_t i = 8; i < png.size();) {
    if (png.size() - i < 12 || be32(png, i) > png.size() - i - 12) return "it ends inside a chunk (cut short)";
    const std::uint32_t length = be32(png, i);
    const std::string type = png.substr(i + 4, 4);
    if (crc32(png, i + 4, 4 + length) != be32(png, i + 8 + length)) return "its " + type + " chunk has a wrong CRC";
    if (i == 8 && (type != "IHDR" || length != 13)) return "it does not begin with an IHDR chunk";
    if (type == "IHDR" && (be32(png, i + 8) != static_cast<std::uint32_t>(width) ||
                           be32(png, i + 12) != static_cast<std::uint32_t>(height)))
      return "it is " + std::to_string(be32(png, i + 8)) + " x " + std::to_string(be32(png, i + 12)) +
             " pixels, not " + std::to_string(width) + " x " + std::to_string(height);
    idat = idat || type == "IDAT";
    if (type == "IEND") return idat ? "" : "it has no image data (no IDAT chunk)";
    i += 12 + length;
  }
  return "it ends before its IEND chunk (cut short)";
}

}  // namespace orchid

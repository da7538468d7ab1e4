// PNG chunk filtering (PNG specification, section 5: signature, then length, type,
// data, CRC for each chunk). No decoding, so no image library is needed.
#include "render/png_chunks.h"

#include <cstdint>

namespace orchid {

std::string strip_png_metadata(const std::string& png) {
  static const std::string signature("\x89PNG\r\n\x1a\n", 8);
  if (png.compare(0, 8, signature) != 0) return png;
  std::string out = signature;
  std::size_t i = 8;
  while (i + 12 <= png.size()) {
    const auto byte = [&](std::size_t k) { return static_cast<std::uint32_t>(static_cast<unsigned char>(png[k])); };
    const std::uint32_t length = byte(i) << 24 | byte(i + 1) << 16 | byte(i + 2) << 8 | byte(i + 3);
    if (length > png.size() - i - 12) return png;  // truncated: leave it for the reader to refuse
    const std::string type = png.substr(i + 4, 4);
    if (type != "tIME" && type != "tEXt" && type != "zTXt" && type != "iTXt") out.append(png, i, 12 + length);
    i += 12 + length;
    if (type == "IEND") return out;
  }
  return png;  // no IEND: not a whole PNG
}

}  // namespace orchid

// Fuzz target for what reads a PNG's bytes before any image library does: the header
// check of `orchidc compare` (declared dimensions against the limits) and the PNG chunk
// filter of renders. Any bytes give an answer, never a crash or a sanitizer report.
#include <cstddef>
#include <cstdint>
#include <string>

#include "imaging/image_header.h"
#include "render/png_chunks.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace orchid;
  const std::string bytes(reinterpret_cast<const char*>(data), size);
  std::string why;
  if (const auto h = png_header(bytes, why)) (void)image_size_refusal(h->width, h->height, h->channels, ImageLimits{});
  (void)strip_png_metadata(bytes);
  return 0;
}

#include "render/png_chunks.h"

#include <gtest/gtest.h>

namespace orchid {
namespace {

std::string chunk(const std::string& type, const std::string& data) {
  std::string out;
  const auto n = static_cast<std::uint32_t>(data.size());
  out += static_cast<char>(n >> 24), out += static_cast<char>(n >> 16), out += static_cast<char>(n >> 8), out += static_cast<char>(n);
  return out + type + data + "CRC!";  // the CRC is not checked, only carried
}

const std::string kSignature("\x89PNG\r\n\x1a\n", 8);

TEST(StripPngMetadata, DropsDatesAndTextAndKeepsTheImage) {
  const std::string png = kSignature + chunk("IHDR", std::string(13, 'h')) + chunk("tIME", "1234567") +
                          chunk("tEXt", "Comment\0Render Date: today") + chunk("IDAT", "pixels") + chunk("IEND", "");
  EXPECT_EQ(strip_png_metadata(png),
            kSignature + chunk("IHDR", std::string(13, 'h')) + chunk("IDAT", "pixels") + chunk("IEND", ""));
}

TEST(StripPngMetadata, LeavesWhatIsNotAPngAlone) {
  EXPECT_EQ(strip_png_metadata("not a png"), "not a png");
  const std::string truncated = kSignature + chunk("IHDR", std::string(13, 'h')).substr(0, 10);
  EXPECT_EQ(strip_png_metadata(truncated), truncated);
}

}  // namespace
}  // namespace orchid

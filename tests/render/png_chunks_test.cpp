#include "render/png_chunks.h"

#include <gtest/gtest.h>

#include <cstdint>
#include <string>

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

// A chunk with its CRC right (PNG specification, annex D).
std::string crc_chunk(const std::string& type, const std::string& data) {
  std::uint32_t c = 0xffffffffu;
  for (const char ch : type + data) {
    c ^= static_cast<unsigned char>(ch);
    for (int k = 0; k < 8; ++k) c = c & 1 ? 0xedb88320u ^ (c >> 1) : c >> 1;
  }
  c ^= 0xffffffffu;
  std::string out = chunk(type, data);
  out.resize(out.size() - 4);
  for (const int shift : {24, 16, 8, 0}) out += static_cast<char>(c >> shift);
  return out;
}

std::string be(std::uint32_t n) {
  return {static_cast<char>(n >> 24), static_cast<char>(n >> 16), static_cast<char>(n >> 8), static_cast<char>(n)};
}

std::string png_of(std::uint32_t width, std::uint32_t height) {
  return kSignature + crc_chunk("IHDR", be(width) + be(height) + std::string("\x08\x02\0\0\0", 5)) +
         crc_chunk("IDAT", "pixels") + crc_chunk("IEND", "");
}

TEST(PngDefect, AcceptsAWholePngOfTheSizeAsked) { EXPECT_EQ(png_defect(png_of(64, 48), 64, 48), ""); }

TEST(PngDefect, RefusesWhatIsNotAPng) {
  EXPECT_EQ(png_defect("", 64, 48), "it is empty");
  EXPECT_EQ(png_defect("this is text, long enough to be mistaken for an image", 64, 48),
            "it does not start with the PNG signature");
}

TEST(PngDefect, RefusesAPngOfAnotherSize) {
  EXPECT_EQ(png_defect(png_of(32, 48), 64, 48), "it is 32 x 48 pixels, not 64 x 48");
}

TEST(PngDefect, RefusesAPngCutShortAnywhere) {
  const std::string whole = png_of(64, 48);
  for (std::size_t n = 8; n < whole.size(); ++n) EXPECT_NE(png_defect(whole.substr(0, n), 64, 48), "") << n;
}

TEST(PngDefect, RefusesAChunkWithAWrongCrcOrNoImageData) {
  std::string png = png_of(64, 48);
  png[png.find("pixels")] = 'P';
  EXPECT_EQ(png_defect(png, 64, 48), "its IDAT chunk has a wrong CRC");
  const std::string header = png_of(64, 48).substr(0, 8 + 25);
  EXPECT_EQ(png_defect(header + crc_chunk("IEND", ""), 64, 48), "it has no image data (no IDAT chunk)");
  EXPECT_EQ(png_defect(kSignature + crc_chunk("IDAT", "pixels") + crc_chunk("IEND", ""), 64, 48),
            "it does not begin with an IHDR chunk");
}

}  // namespace
}  // namespace orchid

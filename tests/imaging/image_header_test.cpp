// Image dimensions checked before a pixel is decoded (issue 10): a PNG's header read by
// hand, and the limits every image of `orchidc compare` must keep.
#include "imaging/image_header.h"

#include <gtest/gtest.h>

#include <cstdint>
#include <string>

namespace orchid {
namespace {

std::string be32(std::uint32_t v) {
  return {static_cast<char>(v >> 24), static_cast<char>(v >> 16), static_cast<char>(v >> 8), static_cast<char>(v)};
}

// The signature and an IHDR (its CRC is not checked here: libpng checks it later).
std::string png_start(std::uint32_t width, std::uint32_t height, char colour) {
  return std::string("\x89PNG\r\n\x1a\n", 8) + be32(13) + "IHDR" + be32(width) + be32(height) +
         std::string{8, colour, 0, 0, 0} + be32(0);
}

TEST(PngHeader, ReadsTheDeclaredSizeAndChannels) {
  std::string why;
  const auto h = png_header(png_start(100000, 100000, 2), why);
  ASSERT_TRUE(h.has_value()) << why;
  EXPECT_EQ(h->width, 100000);
  EXPECT_EQ(h->height, 100000);
  EXPECT_EQ(h->channels, 3);
  EXPECT_EQ(png_header(png_start(1, 1, 0), why)->channels, 1);
  EXPECT_EQ(png_header(png_start(1, 1, 3), why)->channels, 4);  // a palette may carry alpha
  EXPECT_EQ(png_header(png_start(1, 1, 4), why)->channels, 2);
  EXPECT_EQ(png_header(png_start(1, 1, 6), why)->channels, 4);
}

TEST(PngHeader, LeavesOtherFormatsToTheModule) {
  std::string why;
  EXPECT_FALSE(png_header("GIF89a", why).has_value());
  EXPECT_EQ(why, "");
  EXPECT_FALSE(png_header("", why).has_value());
  EXPECT_EQ(why, "");
}

TEST(PngHeader, RefusesAPngWhoseHeaderIsNotOne) {
  std::string why;
  const std::string good = png_start(4, 4, 2);
  EXPECT_FALSE(png_header(good.substr(0, 20), why));
  EXPECT_EQ(why, "not a PNG: its first chunk is not a header (IHDR)");
  EXPECT_FALSE(png_header(png_start(4, 4, 5), why));
  EXPECT_EQ(why, "not a PNG: its header has colour type 5");
  EXPECT_FALSE(png_header(png_start(0, 4, 2), why));
  EXPECT_EQ(why, "not a PNG: its header says 0 x 4 pixels");
  EXPECT_FALSE(png_header(png_start(0x80000000u, 4, 2), why));
}

TEST(ImageSizeRefusal, AdmitsTheLimitsAndRefusesOnePast) {
  const ImageLimits limits;
  EXPECT_EQ(image_size_refusal(4096, 4096, 4, limits), "");
  EXPECT_EQ(image_size_refusal(16384, 1024, 4, limits), "");
  EXPECT_EQ(image_size_refusal(16385, 1, 1, limits), "the image is 16385 x 1 pixels, more than the limit of 16384 on a side");
  EXPECT_EQ(image_size_refusal(4097, 4096, 1, limits),
            "the image is 4097 x 4096 pixels, more than the limit of 16777216 pixels");
  EXPECT_EQ(image_size_refusal(4096, 4096, 5, limits),
            "the image is 4096 x 4096 pixels of 5 channels, more than the limit of 67108864 values");
  EXPECT_EQ(image_size_refusal(0, 5, 3, limits), "the image is 0 x 5 pixels: no pixels");
}

}  // namespace
}  // namespace orchid

// Images through the module orchidc loads on demand: finding and loading it, reading
// PNGs, comparing them channel by channel, and writing the difference as a PNG that
// reads back as it should. The PNGs are written here by hand (stored, uncompressed
// deflate), so that no image library checks itself.
#include "imaging/imaging.h"

#include <gtest/gtest.h>

#if defined(__SANITIZE_ADDRESS__)
#include <sanitizer/lsan_interface.h>
#endif

#include <sys/stat.h>

#include <algorithm>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <string>
#include <vector>

#include "scratch_dir.h"

namespace orchid {
namespace {

// The module CMake built for these tests (the unit tests do not run beside it), unless
// ORCHID_IMAGING_MODULE already names one.
void use_built_module() { ::setenv("ORCHID_IMAGING_MODULE", ORCHID_TEST_IMAGING_MODULE, 0); }

std::uint32_t crc32(const std::string& bytes) {
  std::uint32_t c = 0xFFFFFFFFu;
  for (unsigned char b : bytes) {
    c ^= b;
    for (int k = 0; k < 8; ++k) c = (c >> 1) ^ (0xEDB88320u & (0u - (c & 1u)));
  }
  return ~c;
}

std::string be32(std::uint32_t v) {
  return {static_cast<char>(v >> 24), static_cast<char>(v >> 16), static_cast<char>(v >> 8), static_cast<char>(v)};
}

std::string chunk(const std::string& type, const std::string& data) {
  return be32(static_cast<std::uint32_t>(data.size())) + type + data + be32(crc32(type + data));
}

// An 8-bit image: `channels` 1 (grey), 3 (RGB) or 4 (RGBA), rows top to bottom.
struct Image {
  int width = 0, height = 0, channels = 3;
  std::vector<std::uint8_t> pixels;
  Image(int w, int h, int c, std::uint8_t fill) : width(w), height(h), channels(c), pixels(w * h * c, fill) {}
  std::uint8_t& at(int x, int y, int c) { return pixels[static_cast<std::size_t>((y * width + x) * channels + c)]; }
};

std::string png_bytes(const Image& image) {
  std::string raw;  // each row after filter type 0
  for (int y = 0; y < image.height; ++y) {
    raw += '\0';
    const auto row = image.pixels.begin() + y * image.width * image.channels;
    raw.append(row, row + image.width * image.channels);
  }
  std::string z = "\x78\x01";  // zlib, deflate, no dictionary
  for (std::size_t i = 0; i == 0 || i < raw.size(); i += 65535) {
    const std::size_t n = std::min<std::size_t>(65535, raw.size() - i);
    z += static_cast<char>(i + n >= raw.size() ? 1 : 0);  // stored block, last one final
    for (const std::size_t v : {n, ~n})
      z += {static_cast<char>(v & 0xFF), static_cast<char>(v >> 8 & 0xFF)};  // LEN, NLEN
    z.append(raw, i, n);
  }
  std::uint32_t a = 1, b = 0;
  for (unsigned char c : raw) a = (a + c) % 65521, b = (b + a) % 65521;
  z += be32(b << 16 | a);
  const char colour = image.channels == 1 ? 0 : image.channels == 3 ? 2 : 6;
  const std::string ihdr = be32(static_cast<std::uint32_t>(image.width)) +
                           be32(static_cast<std::uint32_t>(image.height)) + std::string{8, colour, 0, 0, 0};
  return std::string("\x89PNG\r\n\x1a\n", 8) + chunk("IHDR", ihdr) + chunk("IDAT", z) + chunk("IEND", "");
}

// A folder of images for one test.
class Scratch : public test::ScratchDir {
 public:
  Scratch() : ScratchDir("imaging_test") {}
  std::string png(const std::string& name, const Image& image) const { return write(name, png_bytes(image)); }
};

using test::read_file;

// Refused, with one problem of `kind` about `file`.
void expect_one_problem(const Problems& problems, ProblemKind kind, const std::string& file) {
  ASSERT_EQ(problems.list().size(), 1u);
  EXPECT_EQ(problems.list()[0].kind, kind);
  EXPECT_EQ(problems.list()[0].file, file);
  const char* says = kind == ProblemKind::CannotOpen ? "cannot open: " : "cannot read the image: ";
  EXPECT_EQ(problems.list()[0].message.rfind(says, 0), 0u) << problems.list()[0].message;
}

// A 16 x 8 gradient, opaque where there is alpha.
Image gradient(int channels = 3) {
  Image image(16, 8, channels, 255);
  for (int y = 0; y < image.height; ++y)
    for (int x = 0; x < image.width; ++x)
      for (int c = 0; c < std::min(channels, 3); ++c)
        image.at(x, y, c) = static_cast<std::uint8_t>(x * 10 + y * 8 + c * 20);
  return image;
}

TEST(ImagingModulePath, IsOrchidImagingModuleWhenSet) {
  const char* old = std::getenv("ORCHID_IMAGING_MODULE");
  const std::string keep = old ? old : "";
  ::setenv("ORCHID_IMAGING_MODULE", "/somewhere/else.so", 1);
  EXPECT_EQ(imaging_module_path(), "/somewhere/else.so");
  ::unsetenv("ORCHID_IMAGING_MODULE");
  // Else beside the executable, or in ../lib/orchidc/ from it.
  const std::string dir = std::filesystem::canonical("/proc/self/exe").parent_path().string();
  const std::string path = imaging_module_path();
  EXPECT_TRUE(path == dir + "/orchidc-imaging.so" || path == dir + "/../lib/orchidc/orchidc-imaging.so") << path;
  if (old) ::setenv("ORCHID_IMAGING_MODULE", keep.c_str(), 1);
}

// Each test with the built module, a folder of its own and the problems found.
class CompareImages : public ::testing::Test {
 protected:
  void SetUp() override { use_built_module(); }
  Scratch s;
  Problems problems;
};

TEST_F(CompareImages, FindsAnImageEqualToItself) {
  const std::string a = s.png("a.png", gradient()), b = s.png("b.png", gradient());
  const auto c = compare_images(a, b, 0.1, "", problems);
  ASSERT_TRUE(c.has_value()) << format_problem(problems.list().at(0));
  EXPECT_TRUE(problems.empty());
  EXPECT_TRUE(c->same_size());
  EXPECT_TRUE(c->same_channels());
  EXPECT_EQ(c->width_a, 16);
  EXPECT_EQ(c->height_a, 8);
  EXPECT_EQ(c->channels_a, 3);
  EXPECT_EQ(c->pixels, 16 * 8);
  EXPECT_EQ(c->pixels_over, 0);
  EXPECT_EQ(c->max_error, 0.0);
  EXPECT_EQ(c->mean_error, 0.0);
}

TEST_F(CompareImages, FindsTheOnePixelThatDiffers) {
  Image other = gradient();
  other.at(5, 3, 0) = static_cast<std::uint8_t>(other.at(5, 3, 0) + 102);  // 0.4 of full scale
  const std::string a = s.png("a.png", gradient()), b = s.png("b.png", other);
  const auto c = compare_images(a, b, 0.1, "", problems);
  ASSERT_TRUE(c.has_value());
  EXPECT_EQ(c->pixels_over, 1);
  EXPECT_EQ(c->max_x, 5);
  EXPECT_EQ(c->max_y, 3);
  EXPECT_NEAR(c->max_error, 0.4, 1e-6);
  EXPECT_NEAR(c->mean_error, 0.4 / (16 * 8 * 3), 1e-6);
  // Under a looser threshold the pixel passes, though the error is still measured.
  const auto loose = compare_images(a, b, 0.5, "", problems);
  ASSERT_TRUE(loose.has_value());
  EXPECT_EQ(loose->pixels_over, 0);
  EXPECT_NEAR(loose->max_error, 0.4, 1e-6);
}

TEST_F(CompareImages, ReportsImagesOfDifferentSizesWithoutAProblem) {
  const std::string a = s.png("a.png", gradient()), b = s.png("b.png", Image(8, 16, 3, 0));
  const auto c = compare_images(a, b, 0.1, "", problems);
  ASSERT_TRUE(c.has_value());
  EXPECT_TRUE(problems.empty());
  EXPECT_FALSE(c->same_size());
  EXPECT_EQ(c->width_b, 8);
  EXPECT_EQ(c->height_b, 16);
}

TEST_F(CompareImages, TellsGreyAndColourAndAlphaApart) {
  const std::string rgb = s.png("rgb.png", gradient(3)), rgba = s.png("rgba.png", gradient(4)),
                    grey = s.png("grey.png", Image(16, 8, 1, 128));
  const auto with_alpha = compare_images(rgb, rgba, 0.1, "", problems);
  ASSERT_TRUE(with_alpha.has_value());
  EXPECT_TRUE(with_alpha->same_size());
  EXPECT_FALSE(with_alpha->same_channels());
  EXPECT_EQ(with_alpha->channels_b, 4);
  const auto with_grey = compare_images(grey, rgb, 0.1, "", problems);
  ASSERT_TRUE(with_grey.has_value());
  EXPECT_EQ(with_grey->channels_a, 1);
  EXPECT_FALSE(with_grey->same_channels());
  EXPECT_TRUE(problems.empty());
}

TEST_F(CompareImages, WritesTheDifferenceBrightenedFourTimesAsAPngThatReadsBack) {
  Image other = gradient();
  other.at(2, 1, 1) = static_cast<std::uint8_t>(other.at(2, 1, 1) + 10);
  other.at(9, 6, 2) = static_cast<std::uint8_t>(other.at(9, 6, 2) - 30);
  const std::string a = s.png("a.png", gradient()), b = s.png("b.png", other), diff = s.file("diff.png");
  ASSERT_TRUE(compare_images(a, b, 0.1, diff, problems).has_value());
  const std::string bytes = read_file(diff);
  ASSERT_GT(bytes.size(), 33u);
  EXPECT_EQ(bytes.substr(0, 8), std::string("\x89PNG\r\n\x1a\n", 8));
  // What it should hold: |a - b| * 4, black elsewhere.
  Image expected(16, 8, 3, 0);
  expected.at(2, 1, 1) = 40;
  expected.at(9, 6, 2) = 120;
  const auto back = compare_images(diff, s.png("expected.png", expected), 0, "", problems);
  ASSERT_TRUE(back.has_value());
  EXPECT_TRUE(back->same_size());
  EXPECT_TRUE(back->same_channels());
  EXPECT_EQ(back->max_error, 0.0);
  EXPECT_EQ(back->pixels_over, 0);
}

TEST_F(CompareImages, LeavesAlphaOutOfTheDifference) {
  const std::string a = s.png("a.png", gradient(4)), b = s.png("b.png", gradient(4)), diff = s.file("diff.png");
  ASSERT_TRUE(compare_images(a, b, 0.1, diff, problems).has_value());
  const auto back = compare_images(diff, s.png("black.png", Image(16, 8, 3, 0)), 0, "", problems);
  ASSERT_TRUE(back.has_value());
  EXPECT_EQ(back->channels_a, 3);
  EXPECT_EQ(back->max_error, 0.0);
}

TEST_F(CompareImages, AMissingImageCannotBeOpened) {
  const std::string a = s.file("none.png"), b = s.png("b.png", gradient());
  EXPECT_FALSE(compare_images(a, b, 0.1, "", problems).has_value());
  expect_one_problem(problems, ProblemKind::CannotOpen, a);
}

TEST_F(CompareImages, WhatIsNotAnImageIsBadInput) {
  const std::string a = s.png("a.png", gradient()), b = s.write("b.png", "this is text, not a PNG\n");
  EXPECT_FALSE(compare_images(a, b, 0.1, "", problems).has_value());
  expect_one_problem(problems, ProblemKind::BadInput, b);
}

// Issue 10: the declared size is checked before a pixel is decoded; a PNG of 100000 x
// 100000 pixels made OpenImageIO ask for 120 GB and crash.
TEST_F(CompareImages, RefusesAPngDeclaredTooBigBeforeDecodingIt) {
  std::string huge = png_bytes(Image(1, 1, 3, 0));
  huge.replace(16, 8, be32(100000) + be32(100000));  // IHDR's width and height; its CRC is now wrong too
  const std::string a = s.write("huge.png", huge), b = s.png("b.png", gradient());
  EXPECT_FALSE(compare_images(a, b, 0.1, "", problems).has_value());
  ASSERT_EQ(problems.size(), 1u);
  EXPECT_EQ(problems.list()[0].kind, ProblemKind::BadInput);
  EXPECT_EQ(format_problem(problems.list()[0]),
            a + ": error: the image is 100000 x 100000 pixels, more than the limit of 16384 on a side");
}

TEST_F(CompareImages, ChecksTheSizeOfOtherFormatsInTheModule) {
  // A binary PNM (not a PNG, so only the module can see its size), 16 x 8 grey.
  const std::string pnm = s.write("a.pgm", "P5\n16 8\n255\n" + std::string(16 * 8, '\x40'));
  ImageLimits limits;
  limits.max_side = 8;
  EXPECT_FALSE(compare_images(pnm, pnm, 0.1, "", problems, limits).has_value());
  expect_one_problem(problems, ProblemKind::BadInput, pnm);
  EXPECT_NE(problems.list()[0].message.find("the image is 16 x 8 pixels of 1 channels"), std::string::npos)
      << problems.list()[0].message;
  Problems fine;
  EXPECT_TRUE(compare_images(pnm, pnm, 0.1, "", fine).has_value());
}

TEST_F(CompareImages, AFifoIsRefusedAtOnce) {
  const std::string fifo = s.file("fifo.png"), b = s.png("b.png", gradient());
  ASSERT_EQ(::mkfifo(fifo.c_str(), 0600), 0);
  EXPECT_FALSE(compare_images(fifo, b, 0.1, "", problems).has_value());  // on main: blocked for ever
  expect_one_problem(problems, ProblemKind::CannotOpen, fifo);
}

TEST_F(CompareImages, APngCutShortIsBadInput) {
  const std::string whole = png_bytes(gradient());
  const std::string a = s.png("a.png", gradient()), b = s.write("b.png", whole.substr(0, whole.size() / 2));
#if defined(__SANITIZE_ADDRESS__)
  // OpenImageIO 2.4 leaks its error message when libpng longjmps out of a short read
  // (PNGInput::PngReadCallback): not orchidc's to mend, so LeakSanitizer looks away.
  __lsan::ScopedDisabler openimageio_leaks;
#endif
  EXPECT_FALSE(compare_images(a, b, 0.1, "", problems).has_value());
  expect_one_problem(problems, ProblemKind::BadInput, b);
}

// In a child process: run alone in its process, as ctest runs it, this test's exit meets
// a LeakSanitizer bug (GCC 12's runtime reads a stale dynamic-TLS vector after glibc's
// _dl_resize_dtv, once OpenImageIO's libraries are loaded, and its tracer dies of
// SIGSEGV after the test passed). The child ends with _Exit, so no leak check runs there.
TEST_F(CompareImages, ADifferenceInAMissingFolderCannotBeCreated) {
  GTEST_FLAG_SET(death_test_style, "threadsafe");
  const std::string a = s.png("a.png", gradient()), diff = s.file("no-folder/diff.png");
  EXPECT_EXIT(
      {
        const bool refused = !compare_images(a, a, 0.1, diff, problems).has_value() && problems.list().size() == 1 &&
                             problems.list()[0].kind == ProblemKind::CannotCreate && problems.list()[0].file == diff;
        if (!refused && !problems.empty()) std::fprintf(stderr, "%s\n", format_problem(problems.list()[0]).c_str());
        std::_Exit(refused ? 0 : 1);
      },
      ::testing::ExitedWithCode(0), "");
}

// In a fresh process (the module is loaded once per process): compare_images with
// ORCHID_IMAGING_MODULE set to `module` exits 0 if it gave one MissingTool problem
// whose message starts with `says`.
void expect_missing_tool(const std::string& module, const std::string& says) {
  GTEST_FLAG_SET(death_test_style, "threadsafe");
  const Scratch s;  // real images: they are read and checked before the module is loaded
  const std::string a = s.png("a.png", Image(2, 2, 3, 0)), b = s.png("b.png", Image(2, 2, 3, 9));
  EXPECT_EXIT(
      {
        ::setenv("ORCHID_IMAGING_MODULE", module.c_str(), 1);
        Problems problems;
        const bool refused = !compare_images(a, b, 0.1, "", problems) && problems.list().size() == 1 &&
                             problems.list()[0].kind == ProblemKind::MissingTool &&
                             problems.list()[0].message.rfind(says, 0) == 0;
        if (!refused && !problems.empty()) std::fprintf(stderr, "%s\n", problems.list()[0].message.c_str());
        std::_Exit(refused ? 0 : 1);
      },
      ::testing::ExitedWithCode(0), "");
}

TEST(ImagingModule, AModuleThatIsNotThereIsAMissingTool) {
  expect_missing_tool(::testing::TempDir() + "no-such-orchidc-imaging.so", "the image module cannot be loaded (");
}

TEST(ImagingModule, AModuleOfAnotherVersionIsAMissingTool) {
  expect_missing_tool(ORCHID_TEST_WRONG_ABI_MODULE, std::string("the image module ") + ORCHID_TEST_WRONG_ABI_MODULE +
                                                        " is from another version of orchidc");
}

}  // namespace
}  // namespace orchid

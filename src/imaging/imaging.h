// Images, through OpenImageIO, loaded only when an image is touched (DESIGN.md
// section 2: linking OpenImageIO costs ~350 ms and ~128 MB at process start). The
// library itself links no image code: this loads the module orchidc-imaging.so with
// dlopen on first use.
#pragma once

#include <optional>
#include <string>

#include "base/problems.h"
#include "imaging/image_header.h"

namespace orchid {

struct ImageComparison {
  int width_a = 0, height_a = 0, width_b = 0, height_b = 0, channels_a = 0, channels_b = 0;
  double mean_error = 0, rms_error = 0, max_error = 0;  // per channel, 0 to 1
  int max_x = 0, max_y = 0;                             // where the largest difference is
  long long pixels = 0, pixels_over = 0;                // pixels with a channel off by more than the threshold
  bool same_size() const { return width_a == width_b && height_a == height_b; }
  bool same_channels() const { return channels_a == channels_b; }
};

// Compares two image files channel by channel. With `diff_path`, also writes the
// absolute difference, brightened four times, as a PNG there. Each file is read through
// the one door for input files (base/input_file.h) and its declared size checked against
// `limits` before a pixel is decoded. A missing module is a MissingTool problem, an
// unreadable image a CannotOpen or BadInput problem, one past the limits BadInput, a diff
// that cannot be written a CannotCreate problem: then nullopt. Images of different
// sizes or channel counts are not a problem: the result says so (same_size,
// same_channels) and measures nothing else.
std::optional<ImageComparison> compare_images(const std::string& a, const std::string& b, double threshold,
                                              const std::string& diff_path, Problems& problems,
                                              const ImageLimits& limits = {});

// Where the module is looked for: $ORCHID_IMAGING_MODULE, else orchidc-imaging.so
// beside the running executable, else ../lib/orchidc/ from it.
std::string imaging_module_path();

}  // namespace orchid

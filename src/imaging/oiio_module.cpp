// orchidc-imaging.so: the only code that touches OpenImageIO. orchidc loads it with
// dlopen when an image is first needed, and hands it the bytes of each image (read
// through its one door for input files), so OpenImageIO itself opens no input.
#include <OpenImageIO/filesystem.h>
#include <OpenImageIO/imagebuf.h>
#include <OpenImageIO/imagebufalgo.h>
#include <OpenImageIO/imageio.h>

#include <algorithm>
#include <cstdio>
#include <cstring>
#include <string>

#include "imaging/module_abi.h"

namespace {

using namespace OIIO;

void set_error(OrchidImageCompare* out, int which, const std::string& message) {
  out->failed_image = which;
  std::snprintf(out->error, sizeof out->error, "%s", message.c_str());
}

// Decodes `image` as floats into `buf`, after checking the size its header declares
// (DESIGN.md section 5: image dimensions are checked before any pixel is decoded).
bool decode(const OrchidImageBytes& image, long long max_side, long long max_values, ImageBuf& buf, std::string& error) {
  Filesystem::IOMemReader proxy(image.data, image.size);
  auto in = ImageInput::open(image.name, nullptr, &proxy);
  if (!in) {
    error = OIIO::geterror();
    return false;
  }
  const ImageSpec& spec = in->spec();
  const long long w = spec.width, h = spec.height, d = spec.depth, c = spec.nchannels;
  if (w <= 0 || h <= 0 || d != 1 || c <= 0 || w > max_side || h > max_side || c > max_values / (w * h)) {
    error = "the image is " + std::to_string(w) + " x " + std::to_string(h) + " pixels of " + std::to_string(c) +
            " channels" + (d != 1 ? " and " + std::to_string(d) + " deep" : "") + ", more than the limit of " +
            std::to_string(max_side) + " on a side and " + std::to_string(max_values) + " values";
    return false;
  }
  buf.reset(ImageSpec(spec.width, spec.height, spec.nchannels, TypeDesc::FLOAT), InitializePixels::No);
  if (!in->read_image(0, 0, 0, spec.nchannels, TypeDesc::FLOAT, buf.localpixels())) {
    error = in->geterror();
    return false;
  }
  return true;
}

// The absolute difference, brightened four times, without alpha, as a PNG at `path`.
bool write_diff(const ImageBuf& A, const ImageBuf& B, const ROI& roi, const char* path, std::string& error) {
  ImageBuf diff = ImageBufAlgo::absdiff(A, B, roi);
  ImageBufAlgo::mul(diff, diff, 4.0f);  // in place: one more image, not two
  if (diff.nchannels() == 4) diff = ImageBufAlgo::channels(diff, 3, {});  // alpha of a difference means nothing
  if (diff.write(path, TypeDesc::UINT8, "png")) return true;
  error = diff.geterror();
  return false;
}

}  // namespace

extern "C" __attribute__((visibility("default"))) int orchid_imaging_abi() { return ORCHID_IMAGING_ABI; }

extern "C" __attribute__((visibility("default"))) int orchid_compare_images(
    const OrchidImageBytes* a, const OrchidImageBytes* b, double threshold, const char* diff_path, long long max_side,
    long long max_values, OrchidImageCompare* out) {
  std::memset(out, 0, sizeof *out);
  try {
    ImageBuf A, B;
    std::string error;
    if (!decode(*a, max_side, max_values, A, error)) return set_error(out, 1, error), 0;
    if (!decode(*b, max_side, max_values, B, error)) return set_error(out, 2, error), 0;
    const ImageSpec &sa = A.spec(), &sb = B.spec();
    out->width_a = sa.width, out->height_a = sa.height, out->width_b = sb.width, out->height_b = sb.height;
    out->channels_a = sa.nchannels, out->channels_b = sb.nchannels;
    if (sa.width != sb.width || sa.height != sb.height || sa.nchannels != sb.nchannels) return 1;
    const ROI roi = get_roi(sa);
    const auto r = ImageBufAlgo::compare(A, B, static_cast<float>(threshold), static_cast<float>(threshold), roi);
    // r.error is set whenever values fail the threshold; only the buffers' own errors are failures.
    if (A.has_error() || B.has_error()) return set_error(out, 0, "comparison failed: " + A.geterror() + B.geterror()), 0;
    out->mean_error = r.meanerror, out->rms_error = r.rms_error, out->max_error = r.maxerror;
    out->max_x = r.maxx, out->max_y = r.maxy;
    out->pixels = static_cast<long long>(sa.width) * sa.height;
    out->pixels_over = static_cast<long long>(r.nfail);
    if (diff_path && *diff_path && !write_diff(A, B, roi, diff_path, error)) return set_error(out, 3, error), 0;
    return 1;
  } catch (const std::exception& e) {
    set_error(out, 0, e.what());
    return 0;
  }
}

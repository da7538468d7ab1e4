// orchidc-imaging.so: the only code that touches OpenImageIO. orchidc loads it with
// dlopen when an image is first needed.
#include <OpenImageIO/imagebuf.h>
#include <OpenImageIO/imagebufalgo.h>

#include <algorithm>
#include <cstdio>
#include <cstring>
#include <string>

#include "imaging/module_abi.h"

namespace {

void set_error(OrchidImageCompare* out, int which, const std::string& message) {
  out->failed_image = which;
  std::snprintf(out->error, sizeof out->error, "%s", message.c_str());
}

}  // namespace

extern "C" __attribute__((visibility("default"))) int orchid_imaging_abi() { return ORCHID_IMAGING_ABI; }

extern "C" __attribute__((visibility("default"))) int orchid_compare_images(const char* a, const char* b, double threshold,
                                                                          const char* diff_path, OrchidImageCompare* out) {
  using namespace OIIO;
  std::memset(out, 0, sizeof *out);
  try {
    ImageBuf A(a), B(b);
    if (!A.read(0, 0, true, TypeDesc::FLOAT)) return set_error(out, 1, A.geterror()), 0;
    if (!B.read(0, 0, true, TypeDesc::FLOAT)) return set_error(out, 2, B.geterror()), 0;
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
    if (diff_path && *diff_path) {
      ImageBuf diff = ImageBufAlgo::absdiff(A, B, roi);
      diff = ImageBufAlgo::mul(diff, 4.0f);
      if (diff.nchannels() == 4) diff = ImageBufAlgo::channels(diff, 3, {});  // alpha of a difference means nothing
      if (!diff.write(diff_path, TypeDesc::UINT8, "png")) return set_error(out, 3, diff.geterror()), 0;
    }
    return 1;
  } catch (const std::exception& e) {
    set_error(out, 0, e.what());
    return 0;
  }
}

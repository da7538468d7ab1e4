// Loading the image module on demand.
#include "imaging/imaging.h"

#include <dlfcn.h>
#include <unistd.h>

#include <cstdlib>

#include "base/input_file.h"
#include "imaging/module_abi.h"

namespace orchid {
namespace {

std::string executable_dir() {
  char buf[4096];
  const ssize_t n = ::readlink("/proc/self/exe", buf, sizeof buf - 1);
  if (n <= 0) return ".";
  std::string path(buf, static_cast<std::size_t>(n));
  return path.substr(0, path.find_last_of('/'));
}

struct Module {
  void* handle = nullptr;
  OrchidCompareImages compare = nullptr;
  std::string error;
};

const Module& module() {
  static const Module m = [] {
    Module mod;
    const std::string path = imaging_module_path();
    mod.handle = ::dlopen(path.c_str(), RTLD_NOW | RTLD_LOCAL);
    if (!mod.handle) {
      const char* why = ::dlerror();
      mod.error = "the image module cannot be loaded (" + std::string(why ? why : path) +
                  "); it is built beside orchidc as orchidc-imaging.so and needs OpenImageIO "
                  "(on Debian: apt-get install libopenimageio2.4)";
      return mod;
    }
    auto abi = reinterpret_cast<OrchidImagingAbi>(::dlsym(mod.handle, "orchid_imaging_abi"));
    mod.compare = reinterpret_cast<OrchidCompareImages>(::dlsym(mod.handle, "orchid_compare_images"));
    if (!abi || abi() != ORCHID_IMAGING_ABI || !mod.compare) {
      mod.compare = nullptr;
      mod.error = "the image module " + path + " is from another version of orchidc";
    }
    return mod;
  }();
  return m;
}

// An image file's bytes, through the one door for input files, and a PNG's declared
// size checked before OpenImageIO sees it.
std::optional<std::string> image_bytes(const std::string& path, const ImageLimits& limits, Problems& problems) {
  std::optional<std::string> bytes = read_input_file(path, limits.max_file_bytes, problems);
  if (!bytes) return std::nullopt;
  std::string why;
  if (const std::optional<PngHeader> h = png_header(*bytes, why))
    why = image_size_refusal(h->width, h->height, h->channels, limits);
  if (why.empty()) return bytes;
  problems.add({ProblemKind::BadInput, path, 0, 0, "", why});
  return std::nullopt;
}

}  // namespace

std::string imaging_module_path() {
  if (const char* env = std::getenv("ORCHID_IMAGING_MODULE"); env && *env) return env;
  const std::string dir = executable_dir();
  const std::string beside = dir + "/orchidc-imaging.so";
  if (::access(beside.c_str(), R_OK) == 0) return beside;
  return dir + "/../lib/orchidc/orchidc-imaging.so";
}

std::optional<ImageComparison> compare_images(const std::string& a, const std::string& b, double threshold,
                                              const std::string& diff_path, Problems& problems,
                                              const ImageLimits& limits) {
  // Read and checked before the module is loaded: a refusal never pays OpenImageIO's start-up.
  const std::optional<std::string> bytes_a = image_bytes(a, limits, problems);
  if (!bytes_a) return std::nullopt;  // refused at once, without reading B
  const std::optional<std::string> bytes_b = image_bytes(b, limits, problems);
  if (!bytes_b) return std::nullopt;
  const Module& m = module();
  if (!m.compare) {
    problems.add({ProblemKind::MissingTool, "", 0, 0, "", m.error});
    return std::nullopt;
  }
  const OrchidImageBytes in_a{a.c_str(), bytes_a->data(), bytes_a->size()};
  const OrchidImageBytes in_b{b.c_str(), bytes_b->data(), bytes_b->size()};
  OrchidImageCompare out{};
  if (!m.compare(&in_a, &in_b, threshold, diff_path.c_str(), limits.max_side, limits.max_values, &out)) {
    const std::string file = out.failed_image == 1 ? a : out.failed_image == 2 ? b : out.failed_image == 3 ? diff_path : "";
    const ProblemKind kind = out.failed_image == 0   ? ProblemKind::ToolFailed
                             : out.failed_image == 3 ? ProblemKind::CannotCreate
                                                     : ProblemKind::BadInput;
    problems.add({kind, file, 0, 0, "", std::string("cannot read the image: ") + out.error});
    return std::nullopt;
  }
  ImageComparison result;
  result.width_a = out.width_a, result.height_a = out.height_a, result.width_b = out.width_b, result.height_b = out.height_b;
  result.channels_a = out.channels_a, result.channels_b = out.channels_b;
  result.mean_error = out.mean_error, result.rms_error = out.rms_error, result.max_error = out.max_error;
  result.max_x = out.max_x, result.max_y = out.max_y;
  result.pixels = out.pixels, result.pixels_over = out.pixels_over;
  return result;
}

}  // namespace orchid

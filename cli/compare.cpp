// orchidc compare A B: glTF against glTF (vertex order ignored, a tolerance), PNG against
// PNG (through OpenImageIO, thresholds); exit 0 when equal, 1 when they differ.
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <optional>
#include <sstream>
#include <string>

#include "base/quote.h"
#include "commands.h"
#include "compare/mesh_compare.h"
#include "export/output_file.h"
#include "imaging/imaging.h"
#include "outputs.h"
#include "render/temp_dir.h"
#include "report.h"
#include "same_file.h"

namespace orchid::cli {
namespace {

enum class Kind { Mesh, Image, Unknown };

Kind kind_of(const std::string& path) {
  if (has_extension(path, ".gltf") || has_extension(path, ".glb")) return Kind::Mesh;
  if (has_extension(path, ".png")) return Kind::Image;
  return Kind::Unknown;
}

int compare_mesh_files(const CompareArgs& args) {
  Problems problems;
  auto a = read_gltf_meshes(args.a, problems);
  auto b = read_gltf_meshes(args.b, problems);
  if (!a || !b) return report(problems);
  const MeshComparison c = compare_meshes(*a, *b, args.tolerance);
  if (c.equal()) {
    std::printf("equal: %zu meshes, %zu vertices, %zu triangles; vertices within %.3g m (largest deviation %.3g m)\n",
                c.meshes, c.vertices, c.triangles, args.tolerance, c.max_deviation);
    return kOk;
  }
  std::printf("differ (%zu difference%s):", c.differences.size(), c.differences.size() == 1 ? "" : "s");
  for (std::size_t i = 0; i < c.differences.size() && i < 8; ++i)
    std::printf("%s mesh %s: %s", i ? ";" : "", quoted_input(c.differences[i].mesh).c_str(), c.differences[i].what.c_str());
  if (c.differences.size() > 8) std::printf("; and %zu more", c.differences.size() - 8);
  std::printf("\n");
  return kDiffer;
}

int compare_image_files(const CompareArgs& args) {
  Problems problems;
  // The difference image is written in a temporary folder (removed, even by a signal),
  // then staged beside its target like any output.
  std::optional<TempDir> folder = args.diff.empty() ? std::nullopt : TempDir::make("orchidc-compare");
  std::string diff_temp;
  if (!args.diff.empty()) {
    if (!folder) {
      problems.add({ProblemKind::Io, args.diff, 0, 0, "", "cannot make a temporary folder for the difference image"});
      return report(problems);
    }
    diff_temp = folder->path() + "/diff.png";
  }
  const std::optional<ImageComparison> compared = compare_images(args.a, args.b, args.threshold, diff_temp, problems);
  std::string diff_bytes;
  if (!diff_temp.empty()) {
    std::ifstream in(diff_temp, std::ios::binary);
    std::stringstream s;
    s << in.rdbuf();
    diff_bytes = s.str();
  }
  folder.reset();
  if (!compared) return report(problems);
  const ImageComparison& c = *compared;
  if (!c.same_size()) {
    std::printf("differ: the images are %dx%d and %dx%d\n", c.width_a, c.height_a, c.width_b, c.height_b);
    return kDiffer;
  }
  if (!c.same_channels()) {  // a grey image is not a colour one, nor RGB an RGBA one
    std::printf("differ: the images have %d and %d channels\n", c.channels_a, c.channels_b);
    return kDiffer;
  }
  const double percent = c.pixels > 0 ? 100.0 * static_cast<double>(c.pixels_over) / static_cast<double>(c.pixels) : 0;
  const bool equal = percent <= args.percent;
  if (!args.diff.empty()) {
    OutputSet files;
    if (!files.stage(args.diff, diff_bytes, problems) || !files.commit(problems)) return report(problems);
  }
  std::printf("%s: %lld of %lld pixels (%.3f%%, allowed %.3g%%) differ by more than %.3g; mean error %.4f, "
              "largest %.3f at (%d, %d)\n",
              equal ? "equal" : "differ", c.pixels_over, c.pixels, percent, args.percent, args.threshold, c.mean_error,
              c.max_error, c.max_x, c.max_y);
  return equal ? kOk : kDiffer;
}

}  // namespace

int run_compare(const CompareArgs& args) {
  // CLI11's range checks let NaN through (every comparison with it is false), and a NaN
  // threshold makes identical files differ.
  const auto refuse = [](const char* option, double value, const char* wanted) {
    std::fprintf(stderr, "orchidc compare: error: %s must be %s, not %g\n", option, wanted, value);
    return kUsage;
  };
  if (!std::isfinite(args.tolerance) || args.tolerance < 0)
    return refuse("--tolerance", args.tolerance, "a distance in metres, 0 or more");
  if (!(args.threshold >= 0 && args.threshold <= 1)) return refuse("--threshold", args.threshold, "from 0 to 1");
  if (!(args.percent >= 0 && args.percent <= 100)) return refuse("--percent", args.percent, "from 0 to 100");
  const Kind ka = kind_of(args.a), kb = kind_of(args.b);
  if (ka == Kind::Unknown || ka != kb) {
    std::fprintf(stderr, "orchidc compare: error: compare two glTF files (.gltf, .glb) or two PNG files, "
                         "not %s and %s\n", quoted_input(args.a, '\'', kQuotedPathChars).c_str(),
                 quoted_input(args.b, '\'', kQuotedPathChars).c_str());
    return kUsage;
  }
  if (ka == Kind::Mesh && !args.diff.empty()) {
    std::fprintf(stderr, "orchidc compare: error: --diff writes a difference image, for PNG files only\n");
    return kUsage;
  }
  if (const int refused = refuse_outputs_over_inputs("compare", {args.a, args.b}, {args.diff})) return refused;
  return ka == Kind::Mesh ? compare_mesh_files(args) : compare_image_files(args);
}

}  // namespace orchid::cli

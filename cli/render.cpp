// orchidc render DOC -o OUT.png: a PNG with an automatic camera, rendered by POV-Ray.
#include <cmath>
#include <cstdio>
#include <optional>
#include <string>
#include <vector>

#include "base/quote.h"
#include "commands.h"
#include "export/output_file.h"
#include "export/pov_writer.h"
#include "load_flower.h"
#include "outputs.h"
#include "render_png.h"
#include "report.h"
#include "same_file.h"

namespace orchid::cli {
namespace {

struct Size {
  int width, height;
};

// "WIDTHxHEIGHT", each 16 to 8192.
std::optional<Size> parse_size(const std::string& text) {
  int w = 0, h = 0;
  char x = 0, rest = 0;
  if (std::sscanf(text.c_str(), "%d%c%d%c", &w, &x, &h, &rest) == 3 && (x == 'x' || x == 'X') && w >= 16 &&
      h >= 16 && w <= 8192 && h <= 8192)
    return Size{w, h};
  return std::nullopt;
}

}  // namespace

int run_render(const RenderArgs& args) {
  PovOptions pov;
  const auto view = parse_view(args.view);
  if (!view) {
    std::fprintf(stderr, "orchidc render: error: --view must be front, three-quarter, side or top, not %s\n", quoted_input(args.view).c_str());
    return kUsage;
  }
  const auto size = parse_size(args.size);
  if (!size) {
    std::fprintf(stderr, "orchidc render: error: --size must be WIDTHxHEIGHT, each 16 to 8192, not %s\n", quoted_input(args.size).c_str());
    return kUsage;
  }
  pov.view = *view, pov.width = size->width, pov.height = size->height;
  const auto quality = parse_quality(args.quality);
  if (!quality) {
    std::fprintf(stderr, "orchidc render: error: --quality must be draft or final, not %s\n", quoted_input(args.quality).c_str());
    return kUsage;
  }
  pov.quality = *quality;
  if (!args.scene.empty() && (args.scene == args.output || !has_extension(args.scene, ".pov"))) {
    std::fprintf(stderr, "orchidc render: error: --scene must be a .pov file other than the output, not %s\n",
                 quoted_input(args.scene, '\'', kQuotedPathChars).c_str());
    return kUsage;
  }
  if (!(args.timeout > 0) || !std::isfinite(args.timeout)) {
    std::fprintf(stderr, "orchidc render: error: --timeout must be a positive number of seconds\n");
    return kUsage;
  }
  if (!has_extension(args.output, ".png")) {
    std::fprintf(stderr, "orchidc render: error: the output must be a .png file, not %s\n", quoted_input(args.output, '\'', kQuotedPathChars).c_str());
    return kUsage;
  }
  std::vector<std::string> inputs = args.ops;
  inputs.push_back(args.document);
  if (const int refused = refuse_outputs_over_inputs("render", inputs, {args.output, args.scene})) return refused;
  Problems problems;
  auto flower = load_flower(args.document, args.ops, problems);
  if (!flower) return report(problems);
  const std::string scene = write_pov(*flower, pov);
  const auto png = render_png(scene, pov, args.timeout, problems);
  if (!png) return report(problems);
  OutputSet files;
  if (!files.stage(args.output, *png, problems)) return report(problems);
  if (!args.scene.empty() && !files.stage(args.scene, scene, problems)) return report(problems);
  if (!files.commit(problems)) return report(problems);
  return kOk;
}

}  // namespace orchid::cli

// orchidc render DOC -o OUT.png: a PNG with an automatic camera, rendered by POV-Ray.
#include <cmath>
#include <cstdio>
#include <optional>
#include <string>

#include "commands.h"
#include "exit_codes.h"
#include "export/output_file.h"
#include "export/pov_writer.h"
#include "load.h"

namespace orchid::cli {
namespace {

struct RenderArgs {
  std::vector<std::string> ops;
  std::string document, output, view = "three-quarter", size = "800x600", quality = "final", scene;
  double timeout = 600;
};

struct Size {
  int width = 0, height = 0;
};

// "WIDTHxHEIGHT", each 16 to 8192; nullopt for anything else.
std::optional<Size> parse_size(const std::string& text) {
  Size s;
  char x = 0;
  char rest = 0;
  if (std::sscanf(text.c_str(), "%d%c%d%c", &s.width, &x, &s.height, &rest) == 3 && (x == 'x' || x == 'X') &&
      s.width >= 16 && s.height >= 16 && s.width <= 8192 && s.height <= 8192)
    return s;
  return std::nullopt;
}

int run_render(const RenderArgs& args) {
  PovOptions pov;
  const std::optional<View> view = parse_view(args.view);
  if (!view) {
    std::fprintf(stderr, "orchidc render: error: --view must be front, three-quarter, side or top, not '%s'\n", args.view.c_str());
    return kUsage;
  }
  pov.view = *view;
  const std::optional<Size> size = parse_size(args.size);
  if (!size) {
    std::fprintf(stderr, "orchidc render: error: --size must be WIDTHxHEIGHT, each 16 to 8192, not '%s'\n", args.size.c_str());
    return kUsage;
  }
  pov.width = size->width, pov.height = size->height;
  const std::optional<Quality> quality = parse_quality(args.quality);
  if (!quality) {
    std::fprintf(stderr, "orchidc render: error: --quality must be draft or final, not '%s'\n", args.quality.c_str());
    return kUsage;
  }
  pov.quality = *quality;
  if (!args.scene.empty() && (args.scene == args.output || !ends_with(args.scene, ".pov"))) {
    std::fprintf(stderr, "orchidc render: error: --scene must be a .pov file other than the output, not '%s'\n",
                 args.scene.c_str());
    return kUsage;
  }
  if (!(args.timeout > 0) || !std::isfinite(args.timeout)) {
    std::fprintf(stderr, "orchidc render: error: --timeout must be a positive number of seconds\n");
    return kUsage;
  }
  if (!ends_with(args.output, ".png")) {
    std::fprintf(stderr, "orchidc render: error: the output must be a .png file, not '%s'\n", args.output.c_str());
    return kUsage;
  }
  Problems problems;
  auto flower = load_flower(args.document, args.ops, problems);
  if (!flower) return report(problems);
  const std::string scene = write_pov(*flower, pov);
  const std::optional<std::string> png = render_png(scene, pov, args.timeout, problems);
  if (!png) return report(problems);
  OutputSet files;
  if (!files.stage(args.output, *png, problems)) return report(problems);
  if (!args.scene.empty() && !files.stage(args.scene, scene, problems)) return report(problems);
  if (!files.commit(problems)) return report(problems);
  return kOk;
}

}  // namespace

void add_render(CLI::App& app, int& exit_code) {
  auto args = std::make_shared<RenderArgs>();
  CLI::App* cmd = app.add_subcommand(
      "render",
      "Render DOC to a PNG with POV-Ray (run with no display, in a temporary folder), with a\n"
      "camera and lights that frame the whole flower. Needs POV-Ray 3.7 on PATH (exit 69 if not)\n"
      "or in $ORCHID_POVRAY.\n\n"
      "Example:\n  orchidc render samples/cutout-flower.json -o flower.png --view front --size 1200x900");
  cmd->add_option("DOC", args->document, "the orchid document (JSON, format \"orchid/1\")")->required();
  cmd->add_option("-o,--output", args->output, "the PNG to write")->required();
  cmd->add_option("--view", args->view, "front, three-quarter, side or top")->capture_default_str();
  cmd->add_option("--size", args->size, "WIDTHxHEIGHT in pixels")->capture_default_str();
  cmd->add_option("--quality", args->quality, "draft (hard shadows, no anti-aliasing) or final")->capture_default_str();
  cmd->add_option("--timeout", args->timeout, "seconds before POV-Ray is stopped")->capture_default_str();
  cmd->add_option("--scene", args->scene, "also write the POV-Ray scene to this file");
  add_ops_option(cmd, args->ops);
  cmd->callback([args, &exit_code] { exit_code = run_render(*args); });
}

}  // namespace orchid::cli

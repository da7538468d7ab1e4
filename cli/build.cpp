// orchidc build DOC -o OUT...: the whole pipeline, one output per -o.
#include <cstdio>
#include <optional>
#include <string>
#include <vector>

#include "commands.h"
#include "exit_codes.h"
#include "export/gltf_writer.h"
#include "export/output_file.h"
#include "export/pov_writer.h"
#include "load.h"

namespace orchid::cli {
namespace {

enum class Format { Gltf, Glb, Pov, Png, Stdout };

struct BuildOptions {
  std::vector<std::string> ops;
  std::string document;
  std::vector<std::string> outputs;
};

int run_build(const BuildOptions& options) {
  std::vector<Format> formats;
  for (const std::string& out : options.outputs) {
    if (out == "-") formats.push_back(Format::Stdout);
    else if (ends_with(out, ".gltf")) formats.push_back(Format::Gltf);
    else if (ends_with(out, ".glb")) formats.push_back(Format::Glb);
    else if (ends_with(out, ".pov")) formats.push_back(Format::Pov);
    else if (ends_with(out, ".png")) formats.push_back(Format::Png);
    else {
      std::fprintf(stderr, "orchidc build: error: cannot tell the format of output '%s' from its extension "
                           "(orchidc writes .gltf, .glb, .pov, .png, or - for glTF on standard output)\n", out.c_str());
      return kUsage;
    }
  }

  Problems problems;
  auto flower = load_flower(options.document, options.ops, problems);
  if (!flower) return report(problems);

  // Every output is made and staged before any is renamed into place.
  OutputSet files;
  std::string to_stdout;
  const PovOptions pov;  // the three-quarter view at 800 x 600, final quality
  for (std::size_t i = 0; i < options.outputs.size(); ++i) {
    std::string bytes;
    switch (formats[i]) {
      case Format::Gltf:
      case Format::Stdout: bytes = write_gltf(*flower, GltfContainer::Text); break;
      case Format::Glb: bytes = write_gltf(*flower, GltfContainer::Binary); break;
      case Format::Pov: bytes = write_pov(*flower, pov); break;
      case Format::Png: {
        std::optional<std::string> png = render_png(write_pov(*flower, pov), pov, RenderOptions().timeout_seconds, problems);
        if (!png) return report(problems);
        bytes = std::move(*png);
        break;
      }
    }
    if (formats[i] == Format::Stdout) to_stdout = bytes;
    else if (!files.stage(options.outputs[i], bytes, problems)) return report(problems);
  }
  return finish_outputs(files, to_stdout, problems, "build");
}

}  // namespace

void add_build(CLI::App& app, int& exit_code) {
  auto options = std::make_shared<BuildOptions>();
  CLI::App* cmd = app.add_subcommand(
      "build",
      "Build a flower: read DOC, make every component's surface, and write each -o OUT.\n"
      "The format follows OUT's extension:\n"
      "  .gltf  glTF 2.0, buffers embedded        .glb  binary glTF\n"
      "  .pov   a self-contained POV-Ray scene    .png  that scene rendered by POV-Ray\n"
      "  -      glTF JSON on standard output\n"
      "Scenes and PNGs use the three-quarter view at 800 x 600; `orchidc render` chooses.\n"
      "Outputs are written whole or not at all.\n\n"
      "Example:\n  orchidc build samples/cutout-flower.json -o out/flower.glb -o out/flower.png");
  cmd->add_option("DOC", options->document, "the orchid document (JSON, format \"orchid/1\")")->required();
  cmd->add_option("-o,--output", options->outputs, "an output file; repeat for several formats")->required();
  add_ops_option(cmd, options->ops);
  cmd->callback([options, &exit_code] { exit_code = run_build(*options); });
}

}  // namespace orchid::cli

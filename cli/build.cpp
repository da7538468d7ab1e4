// orchidc build DOC -o OUT...: the whole pipeline, one output per -o.
#include <cstdio>
#include <optional>
#include <string>
#include <vector>

#include "base/quote.h"
#include "commands.h"
#include "export/gltf_writer.h"
#include "export/output_file.h"
#include "export/pov_writer.h"
#include "load_flower.h"
#include "outputs.h"
#include "render/povray.h"
#include "render_png.h"
#include "report.h"
#include "same_file.h"

namespace orchid::cli {
namespace {

enum class Format { Gltf, Glb, Pov, Png, Stdout };

std::optional<Format> format_of(const std::string& out) {
  if (out == "-") return Format::Stdout;
  if (has_extension(out, ".gltf")) return Format::Gltf;
  if (has_extension(out, ".glb")) return Format::Glb;
  if (has_extension(out, ".pov")) return Format::Pov;
  if (has_extension(out, ".png")) return Format::Png;
  return std::nullopt;
}

}  // namespace

int run_build(const BuildArgs& args) {
  std::vector<Format> formats;
  for (const std::string& out : args.outputs) {
    const auto format = format_of(out);
    if (!format) {
      std::fprintf(stderr, "orchidc build: error: cannot tell the format of output %s from its extension "
                           "(orchidc writes .gltf, .glb, .pov, .png, or - for glTF on standard output)\n",
                   quoted_input(out, '\'', kQuotedPathChars).c_str());
      return kUsage;
    }
    formats.push_back(*format);
  }
  std::vector<std::string> inputs = args.ops;
  inputs.push_back(args.document);
  if (const int refused = refuse_outputs_over_inputs("build", inputs, args.outputs)) return refused;

  Problems problems;
  auto flower = load_flower(args.document, args.ops, problems);
  if (!flower) return report(problems);

  // Every output is made and staged before any is renamed into place.
  OutputSet files;
  std::string to_stdout;
  const PovOptions pov;  // the three-quarter view at 800 x 600, final quality
  for (std::size_t i = 0; i < args.outputs.size(); ++i) {
    std::string bytes;
    switch (formats[i]) {
      case Format::Gltf:
      case Format::Stdout:
      case Format::Glb: {
        auto gltf = write_gltf(*flower, formats[i] == Format::Glb ? GltfContainer::Binary : GltfContainer::Text, problems);
        if (!gltf) return report(problems);
        bytes = std::move(*gltf);
        break;
      }
      case Format::Pov: bytes = write_pov(*flower, pov); break;
      case Format::Png: {
        auto png = render_png(write_pov(*flower, pov), pov, RenderOptions().timeout_seconds, problems);
        if (!png) return report(problems);
        bytes = std::move(*png);
        break;
      }
    }
    if (formats[i] == Format::Stdout) to_stdout = bytes;
    else if (!files.stage(args.outputs[i], bytes, problems)) return report(problems);
  }
  return finish_outputs(files, to_stdout, problems, "build");
}

}  // namespace orchid::cli

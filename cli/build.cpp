// orchidc build DOC -o OUT...: the whole pipeline, one output per -o.
#include <cstdio>
#include <string>
#include <vector>

#include "commands.h"
#include "document/read_document.h"
#include "exit_codes.h"
#include "export/gltf_writer.h"
#include "export/output_file.h"
#include "flower/flower.h"

namespace orchid::cli {
namespace {

enum class Format { Gltf, Glb, Stdout };

bool ends_with(const std::string& s, const std::string& suffix) {
  return s.size() >= suffix.size() && s.compare(s.size() - suffix.size(), suffix.size(), suffix) == 0;
}

struct BuildOptions {
  std::string document;
  std::vector<std::string> outputs;
};

int run_build(const BuildOptions& options) {
  std::vector<Format> formats;
  for (const std::string& out : options.outputs) {
    if (out == "-")
      formats.push_back(Format::Stdout);
    else if (ends_with(out, ".gltf"))
      formats.push_back(Format::Gltf);
    else if (ends_with(out, ".glb"))
      formats.push_back(Format::Glb);
    else {
      std::fprintf(stderr, "orchidc build: error: cannot tell the format of output '%s' from its extension "
                           "(this version writes .gltf, .glb, or - for glTF on standard output)\n", out.c_str());
      return kUsage;
    }
  }

  Problems problems;
  auto doc = read_document_file(options.document, problems);
  if (!doc) return report(problems);
  auto flower = build_flower(*doc, problems);
  if (!flower) return report(problems);

  // Every output is made and staged before any is renamed into place.
  OutputSet files;
  std::string to_stdout;
  for (std::size_t i = 0; i < options.outputs.size(); ++i) {
    const std::string bytes = write_gltf(*flower, formats[i] == Format::Glb ? GltfContainer::Binary : GltfContainer::Text);
    if (formats[i] == Format::Stdout) {
      to_stdout = bytes;
    } else if (!files.stage(options.outputs[i], bytes, problems)) {
      return report(problems);
    }
  }
  if (!files.commit(problems)) return report(problems);
  if (!to_stdout.empty()) {
    if (std::fwrite(to_stdout.data(), 1, to_stdout.size(), stdout) != to_stdout.size() || std::fflush(stdout) != 0) {
      std::fprintf(stderr, "orchidc build: error: cannot write to standard output\n");
      return kIoError;
    }
  }
  return kOk;
}

}  // namespace

void add_build(CLI::App& app, int& exit_code) {
  auto options = std::make_shared<BuildOptions>();
  CLI::App* cmd = app.add_subcommand(
      "build",
      "Build a flower: read DOC, make every component's surface, and write each -o OUT.\n"
      "The format follows OUT's extension: .gltf (glTF 2.0, buffers embedded), .glb (binary glTF),\n"
      "or - (glTF JSON on standard output). Outputs are written whole or not at all.\n\n"
      "Example:\n  orchidc build samples/cutouts/mitten.json -o out/mitten.glb -o out/mitten.gltf");
  cmd->add_option("DOC", options->document, "the orchid document (JSON, format \"orchid/1\")")->required();
  cmd->add_option("-o,--output", options->outputs, "an output file; repeat for several formats")->required();
  cmd->callback([options, &exit_code] { exit_code = run_build(*options); });
}

}  // namespace orchid::cli

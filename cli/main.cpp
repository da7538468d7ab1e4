// orchidc: a headless batch modeller for orchid flowers. This file is the command line:
// every subcommand's arguments and help, parsed by CLI11, handed as plain values to the
// run_* functions of the subcommands' own files (cli/commands.h). It is the only file
// that includes CLI11, which costs seconds of compile time in every file that does.
#include <cstdio>
#include <exception>
#include <iostream>
#include <memory>
#include <sstream>

#include <CLI/CLI.hpp>

#include "base/quote.h"
#include "commands.h"
#include "exit_codes.h"
#include "signals.h"
#include "standard_output.h"
#include "version.h"

namespace orchid::cli {
namespace {

const char* const kDocument =
    "the orchid document (JSON, format \"orchid/1\"), or an Inkscape SVG drawing\n"
    "(layers, groups and data-orchid-* attributes; see the README)";

void add_ops_option(CLI::App* cmd, std::vector<std::string>& ops) {
  cmd->add_option("--ops", ops,
                  "an operations file (format \"orchid-ops/1\"); its operations run after the\n"
                  "document's; repeat for several, applied in order");
}

// A subcommand over DOC with --ops files, and with repeated -o outputs when `args`
// has them (build and analyze).
template <class Args>
CLI::App* add_document_command(CLI::App& app, const char* name, const char* help, Args& args, const char* outputs) {
  CLI::App* cmd = app.add_subcommand(name, help);
  cmd->add_option("DOC", args.document, kDocument)->required();
  if (outputs) cmd->add_option("-o,--output", args.outputs, outputs)->required();
  add_ops_option(cmd, args.ops);
  return cmd;
}

void add_build(CLI::App& app, int& exit_code) {
  auto args = std::make_shared<BuildArgs>();
  CLI::App* cmd = add_document_command(app,
      "build",
      "Build a flower: read DOC, make every component's surface, and write each -o OUT.\n"
      "The format follows OUT's extension:\n"
      "  .gltf  glTF 2.0, buffers embedded        .glb  binary glTF\n"
      "  .pov   a self-contained POV-Ray scene    .png  that scene rendered by POV-Ray\n"
      "  -      glTF JSON on standard output\n"
      "Scenes and PNGs use the three-quarter view at 800 x 600; `orchidc render` chooses.\n"
      "Outputs are written whole or not at all.\n\n"
      "Example:\n  orchidc build samples/cutout-flower.json -o out/flower.glb -o out/flower.png",
      *args, "an output file; repeat for several formats");
  cmd->callback([args, &exit_code] { exit_code = run_build(*args); });
}

void add_check(CLI::App& app, int& exit_code) {
  auto args = std::make_shared<CheckArgs>();
  CLI::App* cmd = app.add_subcommand(
      "check",
      "Validate DOC without writing anything: the format, every stroke, and whether each\n"
      "outline can be a sheet of paper (it is preprocessed and triangulated, as build would).\n"
      "Prints 'DOC: ok' and exits 0, or prints each problem as FILE:LINE:COL: error: ... and exits 65.");
  cmd->add_option("DOC", args->document, kDocument)->required();
  add_ops_option(cmd, args->ops);
  cmd->callback([args, &exit_code] { exit_code = run_check(*args); });
}

void add_render(CLI::App& app, int& exit_code) {
  auto args = std::make_shared<RenderArgs>();
  CLI::App* cmd = app.add_subcommand(
      "render",
      "Render DOC to a PNG with POV-Ray (run with no display, in a temporary folder), with a\n"
      "camera and lights that frame the whole flower. Needs POV-Ray 3.7 on PATH (exit 69 if not)\n"
      "or in $ORCHID_POVRAY.\n\n"
      "Example:\n  orchidc render samples/cutout-flower.json -o flower.png --view front --size 1200x900");
  cmd->add_option("DOC", args->document, kDocument)->required();
  cmd->add_option("-o,--output", args->output, "the PNG to write")->required();
  cmd->add_option("--view", args->view, "front, three-quarter, side or top")->capture_default_str();
  cmd->add_option("--size", args->size, "WIDTHxHEIGHT in pixels")->capture_default_str();
  cmd->add_option("--quality", args->quality, "draft (hard shadows, no anti-aliasing) or final")->capture_default_str();
  cmd->add_option("--timeout", args->timeout, "seconds before POV-Ray is stopped")->capture_default_str();
  cmd->add_option("--scene", args->scene, "also write the POV-Ray scene to this file");
  add_ops_option(cmd, args->ops);
  cmd->callback([args, &exit_code] { exit_code = run_render(*args); });
}

void add_analyze(CLI::App& app, int& exit_code) {
  auto args = std::make_shared<AnalyzeArgs>();
  CLI::App* cmd = add_document_command(app,
      "analyze",
      "The fold analysis of every cutout in DOC (sculpture paper, sections 5 and 6.2): triangles\n"
      "classed terminal, sleeve or junction on the boundary-only triangulation, small branches\n"
      "pruned, fold axes and the foldable areas on either side of each.\n"
      "  .json  format \"orchid-analysis/1\", document units, canvas coordinates\n"
      "  .svg   a picture: triangles coloured by class (pruned ones faded), axes numbered,\n"
      "         foldable areas outlined\n\n"
      "Example:\n  orchidc analyze samples/cutouts/mitten.json -o mitten.svg -o mitten.json",
      *args, "an output file; repeat for both");
  cmd->callback([args, &exit_code] { exit_code = run_analyze(*args); });
}

void add_compare(CLI::App& app, int& exit_code) {
  auto args = std::make_shared<CompareArgs>();
  CLI::App* cmd = app.add_subcommand(
      "compare",
      "Compare A with B and print one line that says how much they differ; exit 0 when they\n"
      "are equal, 1 when they differ.\n"
      "  glTF (.gltf, .glb): meshes matched by node name; the order of vertices and triangles is\n"
      "    ignored; every vertex must have its match within --tolerance (metres).\n"
      "  PNG: through OpenImageIO; equal when at most --percent of the pixels have a channel off\n"
      "    by more than --threshold (0 to 1); --diff writes the difference, brightened 4x.\n\n"
      "Examples:\n  orchidc compare golden/flower-expected.glb out/flower.glb\n"
      "  orchidc compare expected.png actual.png --diff diff.png");
  cmd->add_option("A", args->a, "the expected file")->required();
  cmd->add_option("B", args->b, "the actual file")->required();
  cmd->add_option("--tolerance", args->tolerance, "glTF: largest distance between matched vertices, metres")
      ->capture_default_str()->check(CLI::NonNegativeNumber);
  cmd->add_option("--threshold", args->threshold, "PNG: largest difference of a channel, 0 to 1")
      ->capture_default_str()->check(CLI::Range(0.0, 1.0));
  cmd->add_option("--percent", args->percent, "PNG: share of pixels allowed over the threshold, percent")
      ->capture_default_str()->check(CLI::Range(0.0, 100.0));
  cmd->add_option("--diff", args->diff, "PNG: write the difference image here");
  cmd->callback([args, &exit_code] { exit_code = run_compare(*args); });
}

void add_convert(CLI::App& app, int& exit_code) {
  auto args = std::make_shared<ConvertArgs>();
  CLI::App* cmd = app.add_subcommand(
      "convert",
      "Write IN, an orchid document, in the other form, so that a drawing can be refined in\n"
      "Inkscape or in a text editor and built either way (both give the same flower):\n"
      "  .svg   an Inkscape drawing: a layer for each run of one kind (sepals, petals, labellum,\n"
      "         column, cutouts), each component a group with its id and data-orchid-* fields, its\n"
      "         strokes as paths (data-orchid-stroke: outline, axis, left, right, profile), the\n"
      "         operations in <metadata>; one SVG user unit is one document unit, y down\n"
      "  .json  an orchid/1 document, from an SVG drawing or a JSON one (tidied)\n"
      "IN is JSON or SVG. --ops files' operations are appended to the document's. OUT is\n"
      "written whole or not at all, and never over IN.\n\n"
      "Examples:\n  orchidc convert samples/cutout-flower.json -o flower.svg     # then open it in Inkscape\n"
      "  orchidc convert flower.svg -o flower.json\n"
      "  orchidc build flower.svg -o flower.glb                        # the same glTF as flower.json's");
  cmd->add_option("IN", args->input, "the orchid document to convert (JSON or SVG)")->required();
  cmd->add_option("-o,--output", args->output, "the file to write: .json or .svg")->required();
  add_ops_option(cmd, args->ops);
  cmd->callback([args, &exit_code] { exit_code = run_convert(*args); });
}

void add_schema(CLI::App& app, int& exit_code) {
  CLI::App* cmd = app.add_subcommand(
      "schema",
      "Print the JSON Schema (draft 2020-12) of orchid documents (\"orchid/1\") and operations\n"
      "files (\"orchid-ops/1\"), for editors and for validating documents in your own CI.");
  cmd->callback([&exit_code] { exit_code = run_schema(); });
}

const char* const kAbout =
    "orchidc builds orchid flowers from sketched strokes, with no display.\n"
    "Write the parts of a flower as strokes in an orchid document (JSON, format \"orchid/1\";\n"
    "`orchidc schema` prints its JSON Schema), or draw them in Inkscape and save an SVG,\n"
    "then build it:\n\n"
    "  orchidc build samples/cutouts/mitten.json -o mitten.glb -o mitten.png\n"
    "  orchidc render samples/cutout-flower.json -o flower.png --view front\n"
    "  orchidc analyze samples/cutouts/mitten.json -o mitten.svg\n"
    "  orchidc compare expected.png actual.png\n"
    "  orchidc convert samples/cutout-flower.json -o flower.svg   (and back: -o flower.json)\n"
    "  orchidc check samples/cutouts/mitten.json\n\n"
    "Exit codes: 0 success, 1 compare found a difference, 64 bad command line, 65 bad input\n"
    "data (each problem printed as FILE:LINE:COL: error: ...), 66 input cannot be opened,\n"
    "69 POV-Ray (or the image module) missing, 70 internal error, 73 output cannot be\n"
    "created, 74 I/O error.";

// Parses and runs; CLI11's own exceptions are its way of saying help, version or a
// usage error, and anything else escaping a command is a bug or memory running out.
int parse_and_run(CLI::App& app, int argc, char** argv, const int& exit_code) {
  // Help and version, taken from CLI11 as text and written checked (standard_output.h).
  auto print = [&app](const CLI::Error& e) {
    std::ostringstream out;
    const int code = app.exit(e, out, std::cerr);
    const std::string text = out.str();
    return write_standard_output("", text.data(), text.size()) ? code : kIoError;
  };
  try {
    app.parse(argc, argv);
  } catch (const CLI::CallForHelp& e) {
    return print(e);
  } catch (const CLI::CallForAllHelp& e) {
    return print(e);
  } catch (const CLI::CallForVersion& e) {
    return print(e);
  } catch (const CLI::ParseError& e) {
    app.exit(e);
    return kUsage;
  } catch (const std::bad_alloc&) {
    std::fprintf(stderr, "orchidc: error: out of memory\n");
    return kInternal;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "orchidc: internal error (a bug in orchidc, please report it): %s\n",
                 orchid::printable(e.what()).c_str());
    return kInternal;
  }
  return exit_code;
}

}  // namespace
}  // namespace orchid::cli

int main(int argc, char** argv) {
  using namespace orchid::cli;
  install_signal_handlers();
  CLI::App app{kAbout, "orchidc"};
  app.set_version_flag("--version", std::string("orchidc ") + orchid::kOrchidVersion);
  app.require_subcommand(1);
  app.fallthrough(false);
  // CLI11's usage errors echo option values raw: escape and cut them (DESIGN.md section 5).
  // Subcommands copy this from the app when they are made, below.
  app.failure_message([](const CLI::App* a, const CLI::Error& e) {
    const std::string what = e.what(), text = CLI::FailureMessage::simple(a, e);
    return orchid::printable(what) + text.substr(what.size());
  });

  int exit_code = kOk;
  add_build(app, exit_code);
  add_check(app, exit_code);
  add_render(app, exit_code);
  add_analyze(app, exit_code);
  add_compare(app, exit_code);
  add_convert(app, exit_code);
  add_schema(app, exit_code);

  // CLI11 would say only "A subcommand is required" for a misspelt one.
  auto is_command = [&app](const char* name) {
    try {
      return app.get_subcommand(name) != nullptr;
    } catch (const CLI::OptionNotFound&) {
      return false;
    }
  };
  if (argc > 1 && argv[1][0] != '-' && !is_command(argv[1])) {
    std::fprintf(stderr, "orchidc: error: unknown command %s (the commands are build, check, render, analyze, compare, convert and schema; "
                         "see orchidc --help)\n", orchid::quoted_input(argv[1]).c_str());
    return kUsage;
  }
  const int code = parse_and_run(app, argc, argv, exit_code);
  // Help, versions, check's "ok", compare's verdict: a success only if they were written.
  if (code != kOk && code != kDiffer) return code;
  const int written = finish_standard_output("");
  return written != kOk ? written : code;
}

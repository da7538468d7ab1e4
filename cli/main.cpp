// orchidc: a headless batch modeller for orchid flowers. This file only wires the
// subcommands together and turns failures into exit codes.
#include <cstdio>
#include <exception>

#include <CLI/CLI.hpp>

#include "commands.h"
#include "exit_codes.h"
#include "version.h"

int main(int argc, char** argv) {
  using namespace orchid::cli;
  CLI::App app{
      "orchidc builds orchid flowers from sketched strokes, with no display.\n"
      "Write the parts of a flower as strokes in an orchid document (JSON, format \"orchid/1\";\n"
      "`orchidc schema` prints its JSON Schema), then build it:\n\n"
      "  orchidc build samples/cutouts/mitten.json -o mitten.glb -o mitten.png\n"
      "  orchidc render samples/cutout-flower.json -o flower.png --view front\n"
      "  orchidc analyze samples/cutouts/mitten.json -o mitten.svg\n"
      "  orchidc compare expected.png actual.png\n"
      "  orchidc check samples/cutouts/mitten.json\n\n"
      "Exit codes: 0 success, 1 compare found a difference, 64 bad command line, 65 bad input\n"
      "data (each problem printed as FILE:LINE:COL: error: ...), 66 input cannot be opened,\n"
      "69 POV-Ray (or the image module) missing, 70 internal error, 73 output cannot be\n"
      "created, 74 I/O error.",
      "orchidc"};
  app.set_version_flag("--version", std::string("orchidc ") + orchid::kOrchidVersion);
  app.require_subcommand(1);
  app.fallthrough(false);

  int exit_code = kOk;
  add_build(app, exit_code);
  add_check(app, exit_code);
  add_render(app, exit_code);
  add_analyze(app, exit_code);
  add_compare(app, exit_code);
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
    std::fprintf(stderr, "orchidc: error: unknown command '%s' (the commands are build, check, render, analyze, compare and schema; "
                         "see orchidc --help)\n", argv[1]);
    return kUsage;
  }
  try {
    app.parse(argc, argv);
  } catch (const CLI::CallForHelp& e) {
    return app.exit(e);
  } catch (const CLI::CallForAllHelp& e) {
    return app.exit(e);
  } catch (const CLI::CallForVersion& e) {
    return app.exit(e);
  } catch (const CLI::ParseError& e) {
    app.exit(e);
    return kUsage;
  } catch (const std::bad_alloc&) {
    std::fprintf(stderr, "orchidc: error: out of memory\n");
    return kInternal;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "orchidc: internal error (a bug in orchidc, please report it): %s\n", e.what());
    return kInternal;
  }
  return exit_code;
}

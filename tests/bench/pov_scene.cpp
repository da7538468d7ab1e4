// pov_scene DOC OUT.pov [--bare]: the scene orchidc renders, or the bare one with the
// same camera and triangles (one light, plain pigments), for scripts/time_render.py.
#include <cstdio>
#include <cstring>
#include <fstream>

#include "document/read_document.h"
#include "export/pov_writer.h"

int main(int argc, char** argv) {
  using namespace orchid;
  if (argc < 3) {
    std::fprintf(stderr, "usage: pov_scene DOC OUT.pov [--bare]\n");
    return 64;
  }
  Problems problems;
  auto doc = read_document_file(argv[1], problems);
  auto flower = doc ? build_flower(*doc, problems) : std::nullopt;
  if (!flower) {
    for (const Problem& p : problems.list()) std::fprintf(stderr, "%s\n", format_problem(p).c_str());
    return 65;
  }
  PovOptions options;
  options.bare = argc > 3 && std::strcmp(argv[3], "--bare") == 0;
  std::ofstream(argv[2]) << write_pov(*flower, options);
  return 0;
}

// The stages the commands share: read the document, build the flower, render it.
#pragma once

#include <cstdio>
#include <vector>

#include <CLI/CLI.hpp>
#include <optional>
#include <string>

#include "document/read_document.h"
#include "exit_codes.h"
#include "export/output_file.h"
#include "export/pov_writer.h"
#include "flower/flower.h"
#include "render/povray.h"

namespace orchid::cli {

inline bool ends_with(const std::string& s, const char* suffix) {
  const std::size_t n = std::char_traits<char>::length(suffix);
  return s.size() >= n && s.compare(s.size() - n, n, suffix) == 0;
}

// Renames the staged outputs into place, then writes `to_stdout` (for an output "-").
// Returns the exit code: the problems reported if the renames failed, else 0 or 74.
inline int finish_outputs(OutputSet& files, const std::string& to_stdout, Problems& problems, const char* command) {
  if (!files.commit(problems)) return report(problems);
  if (!to_stdout.empty() &&
      (std::fwrite(to_stdout.data(), 1, to_stdout.size(), stdout) != to_stdout.size() || std::fflush(stdout) != 0)) {
    std::fprintf(stderr, "orchidc %s: error: cannot write to standard output\n", command);
    return kIoError;
  }
  return kOk;
}

// The document, then each --ops file's operations after its own, in the order given.
// `fold_stretch`: work out what each fold stretches (only the analysis shows it).
inline std::optional<Flower> load_flower(const std::string& path, const std::vector<std::string>& ops_files,
                                         Problems& problems, bool fold_stretch = false) {
  auto doc = read_document_file(path, problems);
  std::vector<Operation> extra;
  for (const std::string& f : ops_files)
    if (auto ops = read_ops_file(f, problems)) extra.insert(extra.end(), ops->begin(), ops->end());
  if (!doc || !problems.empty()) return std::nullopt;
  BuildLimits limits;
  limits.fold_stretch = fold_stretch;
  return build_flower(*doc, problems, limits, extra);
}

inline void add_ops_option(CLI::App* cmd, std::vector<std::string>& ops) {
  cmd->add_option("--ops", ops,
                  "an operations file (format \"orchid-ops/1\"); its operations run after the\n"
                  "document's; repeat for several, applied in order");
}

// Renders `scene` (written for `pov`) with POV-Ray and prints POV-Ray's warnings;
// nullopt on failure, with the problems saying why.
inline std::optional<std::string> render_png(const std::string& scene, const PovOptions& pov, double timeout_seconds,
                                             Problems& problems) {
  RenderOptions render;
  render.width = pov.width, render.height = pov.height, render.quality = pov.quality;
  render.timeout_seconds = timeout_seconds;
  const RenderResult r = render_pov(scene, render, problems);
  for (const std::string& w : r.warnings) std::fprintf(stderr, "orchidc: warning: POV-Ray: %s\n", w.c_str());
  return r.png;
}

}  // namespace orchid::cli

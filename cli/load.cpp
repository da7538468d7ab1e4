#include "load.h"

#include <cstdio>

#include "document/read_document.h"
#include "exit_codes.h"
#include "render/povray.h"

namespace orchid::cli {

bool ends_with(const std::string& s, const char* suffix) {
  const std::size_t n = std::char_traits<char>::length(suffix);
  return s.size() >= n && s.compare(s.size() - n, n, suffix) == 0;
}

std::optional<Flower> load_flower(const std::string& path, const std::vector<std::string>& ops_files,
                                  Problems& problems, bool fold_stretch) {
  auto doc = read_document_file(path, problems);
  std::vector<Operation> extra;
  for (const std::string& f : ops_files)
    if (auto ops = read_ops_file(f, problems)) extra.insert(extra.end(), ops->begin(), ops->end());
  if (!doc || !problems.empty()) return std::nullopt;
  BuildLimits limits;
  limits.fold_stretch = fold_stretch;
  return build_flower(*doc, problems, limits, extra);
}

int finish_outputs(OutputSet& files, const std::string& to_stdout, Problems& problems, const char* command) {
  if (!files.commit(problems)) return report(problems);
  if (!to_stdout.empty() &&
      (std::fwrite(to_stdout.data(), 1, to_stdout.size(), stdout) != to_stdout.size() || std::fflush(stdout) != 0)) {
    std::fprintf(stderr, "orchidc %s: error: cannot write to standard output\n", command);
    return kIoError;
  }
  return kOk;
}

std::optional<std::string> render_png(const std::string& scene, const PovOptions& pov, double timeout_seconds,
                                      Problems& problems) {
  RenderOptions render;
  render.width = pov.width, render.height = pov.height, render.quality = pov.quality;
  render.timeout_seconds = timeout_seconds;
  const RenderResult r = render_pov(scene, render, problems);
  for (const std::string& w : r.warnings) std::fprintf(stderr, "orchidc: warning: POV-Ray: %s\n", w.c_str());
  return r.png;
}

}  // namespace orchid::cli

#include "load_flower.h"

#include "document/read_document.h"

namespace orchid::cli {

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

}  // namespace orchid::cli

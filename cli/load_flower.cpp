#include "load_flower.h"

#include "base/budget.h"
#include "document/input_budget.h"
#include "document/read_document.h"

namespace orchid::cli {

std::optional<Flower> load_flower(const std::string& path, const std::vector<std::string>& ops_files,
                                  Problems& problems, bool fold_stretch) {
  std::vector<std::string> inputs = {path};
  inputs.insert(inputs.end(), ops_files.begin(), ops_files.end());
  if (!inputs_within_budget(inputs, budget::kCommandBytes, problems)) return std::nullopt;  // before any is read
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

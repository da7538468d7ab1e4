// What every command that reads a document does first: read it and its operations
// files, and build the flower.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "flower/flower.h"

namespace orchid::cli {

// The document, then each --ops file's operations after its own, in the order given.
// `fold_stretch`: work out what each fold stretches (only the analysis shows it).
std::optional<Flower> load_flower(const std::string& path, const std::vector<std::string>& ops_files,
                                  Problems& problems, bool fold_stretch = false);

}  // namespace orchid::cli

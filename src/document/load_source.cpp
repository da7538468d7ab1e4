// Loading an input file through the one door (base/input_file.h): a regular file within
// the size limit, never a blocking open, read in one go.
#include "document/load_source.h"

#include <utility>

#include "base/input_file.h"

namespace orchid {

std::optional<SourceFile> load_source(const std::string& path, std::size_t max_bytes, Problems& problems) {
  std::optional<std::string> text = read_input_file(path, max_bytes, problems);
  if (!text) return std::nullopt;
  return SourceFile(path, std::move(*text));
}

}  // namespace orchid

// Adding up the sizes of a command's input files, by stat, before reading any.
#include "document/input_budget.h"

#include <sys/stat.h>

namespace orchid {

bool inputs_within_budget(const std::vector<std::string>& paths, std::size_t budget, Problems& problems) {
  std::size_t total = 0;
  for (const std::string& path : paths) {
    struct stat st {};
    if (stat(path.c_str(), &st) != 0 || !S_ISREG(st.st_mode)) continue;  // stat opens nothing: a FIFO cannot block it
    total += static_cast<std::size_t>(st.st_size);
    if (total > budget) {
      problems.add({ProblemKind::BadInput, path, 0, 0, "",
                    "with this file the inputs of the command come to " + std::to_string(total) +
                        " bytes, more than the budget of " + std::to_string(budget) + " for one command"});
      return false;
    }
  }
  return true;
}

}  // namespace orchid

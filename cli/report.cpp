// Problems printed for a person, and mapped to the exit codes of DESIGN.md section 5.
#include <algorithm>
#include <cstdio>
#include <tuple>

#include "report.h"

namespace orchid::cli {

int report(const Problems& problems) {
  // In the order of the file, whatever order the checks found them in.
  std::vector<Problem> sorted = problems.list();
  std::stable_sort(sorted.begin(), sorted.end(), [](const Problem& a, const Problem& b) {
    return std::tie(a.file, a.line, a.column) < std::tie(b.file, b.line, b.column);
  });
  for (const Problem& p : sorted) std::fprintf(stderr, "%s\n", format_problem(p).c_str());
  if (problems.dropped() > 0) std::fprintf(stderr, "... and %zu more problems\n", problems.dropped());
  if (problems.empty()) return kOk;
  switch (problems.worst()) {
    case ProblemKind::BadInput: return kDataError;
    case ProblemKind::CannotOpen: return kNoInput;
    case ProblemKind::CannotCreate: return kCannotCreate;
    case ProblemKind::Io: return kIoError;
    case ProblemKind::MissingTool: return kUnavailable;
    case ProblemKind::ToolFailed: return kInternal;
  }
  return kInternal;
}

}  // namespace orchid::cli

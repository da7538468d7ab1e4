#include <cstdio>

#include "exit_codes.h"

namespace orchid::cli {

int report(const Problems& problems) {
  for (const Problem& p : problems.list()) std::fprintf(stderr, "%s\n", format_problem(p).c_str());
  if (problems.empty()) return kOk;
  switch (problems.worst()) {
    case ProblemKind::BadInput: return kDataError;
    case ProblemKind::CannotOpen: return kNoInput;
    case ProblemKind::CannotCreate: return kCannotCreate;
    case ProblemKind::Io: return kIoError;
  }
  return kInternal;
}

}  // namespace orchid::cli

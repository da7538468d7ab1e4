// Problems, as the person at the terminal reads them, and the exit code they mean.
#pragma once

#include "base/problems.h"
#include "exit_codes.h"

namespace orchid::cli {

// Prints every problem to stderr, one per line in the order of the files, and returns
// the exit code (DESIGN.md section 5) of the most serious one.
int report(const Problems& problems);

}  // namespace orchid::cli

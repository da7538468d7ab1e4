// Exit codes of DESIGN.md section 5 (the BSD sysexits values).
#pragma once

namespace orchid::cli {

enum ExitCode : int {
  kOk = 0,
  kDiffer = 1,        // compare: the inputs differ
  kUsage = 64,        // bad command line
  kDataError = 65,    // bad input data
  kNoInput = 66,      // an input cannot be opened
  kUnavailable = 69,  // a needed tool is missing
  kInternal = 70,     // a bug
  kCannotCreate = 73, // an output cannot be created
  kIoError = 74,      // I/O error while reading or writing
};

}  // namespace orchid::cli

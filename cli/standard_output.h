// Standard output checked, not assumed: a command that prints (help, check, compare,
// schema, build -o -) and cannot, because stdout is a full disk, /dev/full, a closed
// pipe or past the file-size limit, says so and exits 74 (DESIGN.md section 5), rather
// than exiting 0 with its output lost.
#pragma once

#include <cstddef>

namespace orchid::cli {

// Writes `n` bytes to stdout and flushes; on failure prints "orchidc COMMAND: error:
// cannot write to standard output: REASON" and returns false.
bool write_standard_output(const char* command, const char* bytes, std::size_t n);

// Flushes stdout (and std::cout, which CLI11's help goes through) and checks that
// nothing written to it failed; kOk, or kIoError with the message above.
int finish_standard_output(const char* command);

}  // namespace orchid::cli

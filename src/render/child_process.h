// Running a program as a child process, as DESIGN.md section 2 asks of POV-Ray: an
// argument vector (no shell), a given environment, inside a folder, with its standard
// input from /dev/null and its output and errors to a log file there, in a process group
// of its own that is killed when it overruns a timeout or when a signal ends orchidc
// (base/cleanup.h), and killed itself if orchidc dies otherwise.
#pragma once

#include <optional>
#include <string>
#include <vector>

namespace orchid {

struct ChildRun {
  std::vector<std::string> argv;  // argv[0] is the program's path
  std::vector<std::string> env;   // "NAME=value", the child's whole environment
  std::string folder;             // the child's working folder
  std::string log = "log.txt";    // in `folder`: the child's standard output and errors
  double timeout_seconds = 600;
};

struct ChildExit {
  bool timed_out = false;  // killed (SIGKILL) past the timeout
  bool exited = false;     // else: exited with `code`, or was killed by `signal`
  int code = 0, signal = 0;
  double seconds = 0;      // wall time from start to exit
  bool ok() const { return !timed_out && exited && code == 0; }
  bool not_started() const { return exited && code == 127; }  // no folder, log or program
};

// Runs the child and waits for it; nullopt, with errno set, if it cannot be started or
// waited for.
std::optional<ChildExit> run_child(const ChildRun& run);

}  // namespace orchid

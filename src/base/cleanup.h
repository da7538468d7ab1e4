// What orchidc must undo if a signal kills it (DESIGN.md section 5: "On SIGINT, SIGTERM
// or SIGHUP orchidc removes its staged files and temporary folders and dies by the same
// signal"): the staged outputs, the temporary folders and the child process that is
// running. A fixed-size registry, filled in advance, so that the signal handler
// (cli/signals.cpp) can act on it with async-signal-safe calls only: no allocation, no
// locks, nothing but unlink, rmdir, open, getdents64, kill and waitpid.
#pragma once

#include <sys/types.h>

#include <csignal>
#include <cstddef>

namespace orchid::cleanup {

constexpr std::size_t kSlots = 64;  // files and folders registered at once

// Registers a file to unlink, or a folder to empty and remove (with everything in it,
// however it got there), if a signal ends orchidc. Returns the slot to pass to `forget`,
// or -1 when every slot is taken or the path is longer than PATH_MAX.
// Register while the signals are blocked (SignalBlock below) from just before the file
// is created until just after it is renamed or removed, so no signal falls in between.
int add_file(const char* path);
int add_folder(const char* path);
void forget(int slot);  // -1 is ignored

// The child process running now, if any: killed with its whole process group, and
// reaped, before the files are removed (else it could write a file after the removal).
// One at a time, as orchidc runs one POV-Ray at a time.
void set_child(pid_t pid);
void clear_child();

// The signal handler's work: kills the child's group, unlinks the files, removes the
// folders. Async-signal-safe; runs at most once per process (later calls return).
void run_on_signal();

// The signals that end orchidc and that it catches to clean up (cli/signals.cpp):
// HUP, INT, QUIT, PIPE, ALRM, TERM, USR1, USR2, XCPU, VTALRM and PROF.
const int* terminating_signals(std::size_t& count);

// Blocks the terminating signals in the calling thread for its lifetime, so that
// creating a file and registering it, or renaming it and forgetting it, is one step
// as far as a signal can tell. A signal sent meanwhile is delivered on destruction.
class SignalBlock {
 public:
  SignalBlock();
  ~SignalBlock();
  SignalBlock(const SignalBlock&) = delete;
  SignalBlock& operator=(const SignalBlock&) = delete;

 private:
  sigset_t previous_;
};

}  // namespace orchid::cleanup

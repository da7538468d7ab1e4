// The registry is static storage written before a signal can need it: each slot holds a
// path copied in at registration and an atomic state, claimed with a compare-exchange,
// published with a release store, read by the handler with an acquire load. Nothing here
// allocates or locks once a slot is filled.
//
// A folder is emptied without knowing its files' names: POV-Ray, or whatever
// $ORCHID_POVRAY names, writes what it likes there (a .pov-state file, a partial image).
// The handler opens it (O_DIRECTORY | O_NOFOLLOW), lists it with the getdents64 system
// call into a buffer on the stack (opendir/readdir allocate, so are not signal-safe),
// unlinks each entry relative to the folder's descriptor, descends into sub-folders up
// to a fixed depth, and repeats from the start until a listing is empty, since removing
// entries while listing may skip some. The child is killed and reaped first, so no one
// writes into the folder while it is emptied.
#include "base/cleanup.h"

#include <fcntl.h>
#include <limits.h>
#include <pthread.h>
#include <sys/syscall.h>
#include <sys/wait.h>
#include <unistd.h>

#include <atomic>
#include <cerrno>
#include <cstring>

namespace orchid::cleanup {
namespace {

enum State : int { kFree = 0, kFilling, kFile, kFolder };

struct Slot {
  std::atomic<int> state{kFree};
  char path[PATH_MAX];
};

Slot slots[kSlots];
std::atomic<pid_t> child{0};
std::atomic<bool> ran{false};

constexpr int kSignals[] = {SIGHUP, SIGINT, SIGQUIT, SIGPIPE, SIGALRM, SIGTERM,
                            SIGUSR1, SIGUSR2, SIGXCPU, SIGVTALRM, SIGPROF};

int add(const char* path, State kind) {
  const std::size_t n = std::strlen(path);
  if (n >= PATH_MAX) return -1;
  for (std::size_t i = 0; i < kSlots; ++i) {
    int expected = kFree;
    if (!slots[i].state.compare_exchange_strong(expected, kFilling)) continue;
    std::memcpy(slots[i].path, path, n + 1);
    slots[i].state.store(kind, std::memory_order_release);
    return static_cast<int>(i);
  }
  return -1;
}

// The layout the getdents64 system call fills (getdents64(2)).
struct LinuxDirent64 {
  ino64_t d_ino;
  off64_t d_off;
  unsigned short d_reclen;
  unsigned char d_type;
  char d_name[1];
};

constexpr int kMaxDepth = 16;  // POV-Ray's HOME is 3 deep; 1 KB of stack per level

// Removes everything in the open folder `fd`; async-signal-safe.
void empty_folder(int fd, int depth) {
  alignas(LinuxDirent64) char buffer[1024];
  for (int pass = 0; pass < 8; ++pass) {
    if (::lseek(fd, 0, SEEK_SET) != 0) return;
    bool listed = false;
    for (;;) {
      const long got = ::syscall(SYS_getdents64, fd, buffer, sizeof buffer);
      if (got <= 0) break;
      for (long at = 0; at < got;) {
        const auto* entry = reinterpret_cast<const LinuxDirent64*>(buffer + at);
        at += entry->d_reclen;
        const char* name = entry->d_name;
        if (name[0] == '.' && (name[1] == 0 || (name[1] == '.' && name[2] == 0))) continue;
        listed = true;
        if (::unlinkat(fd, name, 0) == 0 || (errno != EISDIR && errno != EPERM)) continue;
        const int sub = ::openat(fd, name, O_RDONLY | O_DIRECTORY | O_NOFOLLOW | O_CLOEXEC);
        if (sub < 0) continue;
        if (depth < kMaxDepth) empty_folder(sub, depth + 1);
        ::close(sub);
        ::unlinkat(fd, name, AT_REMOVEDIR);
      }
    }
    if (!listed) return;
  }
}

void remove_folder(const char* path) {
  const int fd = ::open(path, O_RDONLY | O_DIRECTORY | O_NOFOLLOW | O_CLOEXEC);
  if (fd < 0) return;
  empty_folder(fd, 0);
  ::close(fd);
  ::rmdir(path);
}

void stop_child() {
  const pid_t pid = child.exchange(0);
  if (pid <= 0) return;
  ::kill(-pid, SIGKILL);  // its process group: a script's own children too
  ::kill(pid, SIGKILL);   // in case it had not made its group yet
  while (::waitpid(pid, nullptr, 0) < 0 && errno == EINTR) {
  }
}

}  // namespace

int add_file(const char* path) { return add(path, kFile); }
int add_folder(const char* path) { return add(path, kFolder); }

void forget(int slot) {
  if (slot >= 0 && static_cast<std::size_t>(slot) < kSlots) slots[slot].state.store(kFree, std::memory_order_release);
}

void set_child(pid_t pid) { child.store(pid); }
void clear_child() { child.store(0); }

void run_on_signal() {
  if (ran.exchange(true)) return;
  const int saved = errno;
  stop_child();
  for (Slot& s : slots)
    if (s.state.load(std::memory_order_acquire) == kFile) ::unlink(s.path);
  for (Slot& s : slots)
    if (s.state.load(std::memory_order_acquire) == kFolder) remove_folder(s.path);
  errno = saved;
}

const int* terminating_signals(std::size_t& count) {
  count = sizeof kSignals / sizeof kSignals[0];
  return kSignals;
}

SignalBlock::SignalBlock() {
  sigset_t set;
  sigemptyset(&set);
  for (const int s : kSignals) sigaddset(&set, s);
  pthread_sigmask(SIG_BLOCK, &set, &previous_);
}

SignalBlock::~SignalBlock() { pthread_sigmask(SIG_SETMASK, &previous_, nullptr); }

}  // namespace orchid::cleanup

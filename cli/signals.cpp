// The handler does only async-signal-safe things: it forwards a signal that reached
// another thread (a library's worker) to the main thread, where base/cleanup.h's
// SignalBlock holds it off while a file is created and registered or renamed and
// forgotten; there it runs the registry's clean-up, puts back the default action,
// and raises the signal again, which ends orchidc as the signal would have.
#include "signals.h"

#include <pthread.h>
#include <unistd.h>

#include <cerrno>
#include <csignal>

#include "base/cleanup.h"

namespace orchid::cli {
namespace {

pthread_t main_thread;

void on_signal(int sig) {
  if (!pthread_equal(pthread_self(), main_thread)) {
    const int saved = errno;
    pthread_kill(main_thread, sig);
    errno = saved;
    return;
  }
  cleanup::run_on_signal();
  ::signal(sig, SIG_DFL);
  ::raise(sig);  // pending while this handler blocks it, then delivered: orchidc ends
  sigset_t set;
  sigemptyset(&set);
  sigaddset(&set, sig);
  ::sigprocmask(SIG_UNBLOCK, &set, nullptr);
  ::_exit(128 + sig);  // not reached
}

}  // namespace

void install_signal_handlers() {
  main_thread = pthread_self();
  std::size_t count = 0;
  const int* signals = cleanup::terminating_signals(count);
  struct sigaction action {};
  action.sa_handler = on_signal;
  sigemptyset(&action.sa_mask);
  for (std::size_t i = 0; i < count; ++i) sigaddset(&action.sa_mask, signals[i]);  // one clean-up at a time
  action.sa_flags = SA_RESTART;
  for (std::size_t i = 0; i < count; ++i) {
    struct sigaction before {};
    // A signal ignored when orchidc started (nohup, a background job) stays ignored.
    if (::sigaction(signals[i], nullptr, &before) == 0 && before.sa_handler == SIG_IGN) continue;
    ::sigaction(signals[i], &action, nullptr);
  }
  // A write past the file-size limit then fails with EFBIG, and is reported. POV-Ray
  // gets the default back (render/child_process.cpp).
  ::signal(SIGXFSZ, SIG_IGN);
  // POV-Ray is waited for: a SIGCHLD ignored by whoever started orchidc would reap it unseen.
  ::signal(SIGCHLD, SIG_DFL);
}

}  // namespace orchid::cli

#include "render/child_process.h"

#include <fcntl.h>
#include <signal.h>
#include <sys/prctl.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cerrno>
#include <chrono>
#include <thread>

#include "base/cleanup.h"

namespace orchid {
namespace {

std::vector<char*> c_strings(std::vector<std::string>& strings) {
  std::vector<char*> out;
  for (std::string& s : strings) out.push_back(s.data());
  out.push_back(nullptr);
  return out;
}

// In the child: a process group of its own, into the folder, its log to a file, then the
// program, dying with orchidc. Only async-signal-safe calls between fork and exec. The
// child gets the signals orchidc held off, handled or ignored back at their defaults
// (those ignored when orchidc started stay ignored): SIGXFSZ too, so a POV-Ray that meets
// the file-size limit dies of it and says so (render/povray.cpp).
[[noreturn]] void become_child(const ChildRun& run, pid_t parent, char* const* argv, char* const* envp) {
  ::setpgid(0, 0);
  ::prctl(PR_SET_PDEATHSIG, SIGKILL);
  if (::getppid() != parent) ::_exit(127);  // orchidc died before the line above
  ::signal(SIGXFSZ, SIG_DFL);
  // orchidc's handlers must not run here: they would remove orchidc's own files.
  std::size_t count = 0;
  const int* signals = cleanup::terminating_signals(count);
  for (std::size_t i = 0; i < count; ++i) {
    struct sigaction now {};
    if (::sigaction(signals[i], nullptr, &now) == 0 && now.sa_handler != SIG_IGN) ::signal(signals[i], SIG_DFL);
  }
  sigset_t none;
  sigemptyset(&none);
  ::sigprocmask(SIG_SETMASK, &none, nullptr);
  if (::chdir(run.folder.c_str()) != 0) ::_exit(127);
  const int log = ::open(run.log.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0600);
  const int null = ::open("/dev/null", O_RDONLY);
  if (log < 0 || null < 0) ::_exit(127);
  ::dup2(null, 0);
  ::dup2(log, 1);
  ::dup2(log, 2);
  ::execve(argv[0], argv, envp);
  ::_exit(127);
}

}  // namespace

std::optional<ChildExit> run_child(const ChildRun& run) {
  std::vector<std::string> args = run.argv, env = run.env;
  const std::vector<char*> argv = c_strings(args), envp = c_strings(env);
  const auto started = std::chrono::steady_clock::now();
  const pid_t parent = ::getpid();
  pid_t pid = -1;
  {
    // Started and registered as one step: a signal in between would leave it running.
    const cleanup::SignalBlock block;
    pid = ::fork();
    if (pid == 0) become_child(run, parent, argv.data(), envp.data());
    if (pid > 0) {
      ::setpgid(pid, pid);  // as the child does: whichever runs first
      cleanup::set_child(pid);
    }
  }
  if (pid < 0) return std::nullopt;
  ChildExit exit;
  int status = 0;
  // Waited for without reaping (WNOWAIT), and forgotten by the registry before it is
  // reaped: the registry never holds a pid that could be another process's.
  auto reap = [&](int flags) {
    siginfo_t info{};
    if (::waitid(P_PID, static_cast<id_t>(pid), &info, WEXITED | WNOWAIT | flags) != 0) return errno == EINTR ? 0 : -1;
    if (info.si_pid != pid) return 0;
    cleanup::clear_child();
    while (::waitpid(pid, &status, 0) < 0 && errno == EINTR) {
    }
    return 1;
  };
  for (;;) {
    const int done = reap(WNOHANG);
    if (done > 0) break;
    if (done < 0) {  // not ours to wait for: no exit to report
      cleanup::clear_child();
      return std::nullopt;
    }
    const double elapsed = std::chrono::duration<double>(std::chrono::steady_clock::now() - started).count();
    if (elapsed > run.timeout_seconds) {
      ::kill(-pid, SIGKILL);  // its group: a script's own children too
      ::kill(pid, SIGKILL);
      while (reap(0) == 0) {
      }
      exit.timed_out = true;
      break;
    }
    std::this_thread::sleep_for(std::chrono::milliseconds(5));
  }
  exit.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - started).count();
  exit.exited = WIFEXITED(status);
  exit.code = exit.exited ? WEXITSTATUS(status) : 0;
  exit.signal = WIFSIGNALED(status) ? WTERMSIG(status) : 0;
  return exit;
}

}  // namespace orchid

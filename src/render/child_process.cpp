#include "render/child_process.h"

#include <fcntl.h>
#include <signal.h>
#include <sys/prctl.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cerrno>
#include <chrono>
#include <thread>

namespace orchid {
namespace {

std::vector<char*> c_strings(std::vector<std::string>& strings) {
  std::vector<char*> out;
  for (std::string& s : strings) out.push_back(s.data());
  out.push_back(nullptr);
  return out;
}

// In the child: into the folder, its log to a file, then the program, dying with
// orchidc. Only async-signal-safe calls between fork and exec.
[[noreturn]] void become_child(const ChildRun& run, char* const* argv, char* const* envp) {
  ::prctl(PR_SET_PDEATHSIG, SIGKILL);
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
  const pid_t pid = ::fork();
  if (pid < 0) return std::nullopt;
  if (pid == 0) become_child(run, argv.data(), envp.data());
  int status = 0;
  ChildExit exit;
  for (;;) {
    const pid_t done = ::waitpid(pid, &status, WNOHANG);
    if (done == pid) break;
    if (done < 0 && errno != EINTR) return std::nullopt;  // not ours to wait for: no exit to report
    const double elapsed = std::chrono::duration<double>(std::chrono::steady_clock::now() - started).count();
    if (elapsed > run.timeout_seconds) {
      ::kill(pid, SIGKILL);
      ::waitpid(pid, &status, 0);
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

// POV-Ray child process. Debian's POV-Ray complains about a missing user povray.conf
// on every run; it runs here with HOME pointing into the temporary folder, which holds
// an empty one, so nothing outside that folder is read or written.
#include "render/povray.h"

#include <fcntl.h>
#include <signal.h>
#include <sys/prctl.h>
#include <sys/stat.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cerrno>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <optional>
#include <sstream>
#include <thread>

#include "render/png_chunks.h"

namespace orchid {
namespace {

bool executable(const std::string& path) { return ::access(path.c_str(), X_OK) == 0; }

std::string read_file(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

bool write_file(const std::string& path, const std::string& bytes) {
  std::ofstream out(path, std::ios::binary);
  out << bytes;
  return static_cast<bool>(out.flush());
}

// A temporary folder, removed with everything in it when this goes out of scope.
class TempDir {
 public:
  // A new folder under $TMPDIR (else /tmp); nullopt, with errno set, if it cannot be made.
  static std::optional<TempDir> make() {
    const char* base = std::getenv("TMPDIR");
    std::string pattern = std::string(base && *base ? base : "/tmp") + "/orchidc-render-XXXXXX";
    if (!::mkdtemp(pattern.data())) return std::nullopt;
    // Absolute, since POV-Ray runs inside it and HOME points into it.
    std::error_code ec;
    const std::string absolute = std::filesystem::absolute(pattern, ec).string();
    return TempDir(ec ? pattern : absolute);
  }
  TempDir(TempDir&& other) noexcept : path_(std::move(other.path_)) { other.path_.clear(); }
  TempDir(const TempDir&) = delete;
  TempDir& operator=(const TempDir&) = delete;
  TempDir& operator=(TempDir&&) = delete;
  ~TempDir() {
    // Everything in it, whatever POV-Ray left (a .pov-state file after a timeout).
    std::error_code ec;
    if (!path_.empty()) std::filesystem::remove_all(path_, ec);  // empty once moved from
  }
  const std::string& path() const { return path_; }

 private:
  explicit TempDir(std::string path) : path_(std::move(path)) {}
  std::string path_;
};

// The lines of a POV-Ray log that a person needs: errors, parse warnings and warnings.
std::vector<std::string> notable_lines(const std::string& log, bool errors) {
  std::vector<std::string> out;
  std::istringstream in(log);
  std::string line;
  bool continuing = false;
  while (std::getline(in, line)) {
    const bool warning = line.find("Possible Parse Error") != std::string::npos ||
                         line.find("Parse Warning") != std::string::npos || line.find("Warning:") == 0;
    const bool error = line.find("Parse Error") != std::string::npos || line.find("Error") == 0 ||
                       line.find("error") != std::string::npos;
    if (warning || (errors && error)) {
      out.push_back(line);
      continuing = true;
    } else if (continuing && !line.empty() && line[0] == ' ' && out.size() < 40) {
      out.back() += " " + line.substr(line.find_first_not_of(' '));  // wrapped text of the same message
    } else {
      continuing = false;
    }
  }
  return out;
}

}  // namespace

std::optional<std::string> find_povray() {
  auto absolute = [](const std::string& p) {
    std::error_code ec;
    const auto a = std::filesystem::absolute(p, ec);
    return ec ? p : a.string();
  };
  if (const char* env = std::getenv("ORCHID_POVRAY"); env && *env)
    return executable(env) ? std::optional<std::string>(absolute(env)) : std::nullopt;
  const char* path = std::getenv("PATH");
  std::string dirs = path ? path : "/usr/bin:/bin";
  std::size_t start = 0;
  while (start <= dirs.size()) {
    const std::size_t end = std::min(dirs.find(':', start), dirs.size());
    const std::string dir = dirs.substr(start, end - start);
    if (!dir.empty() && executable(dir + "/povray")) return absolute(dir + "/povray");
    start = end + 1;
  }
  return std::nullopt;
}

RenderResult render_pov(const std::string& scene, const RenderOptions& options, Problems& problems) {
  RenderResult result;
  const std::optional<std::string> found = find_povray();
  if (!found) {
    const char* env = std::getenv("ORCHID_POVRAY");
    problems.add({ProblemKind::MissingTool, "", 0, 0, "",
                  env && *env ? std::string("ORCHID_POVRAY names '") + env + "', which is not an executable program"
                              : "POV-Ray is not installed (no 'povray' on PATH, and ORCHID_POVRAY is not set); "
                                "on Debian: apt-get install povray"});
    return result;
  }
  const std::string& povray = *found;
  const std::optional<TempDir> temp = TempDir::make();
  if (!temp || ::mkdir((temp->path() + "/home").c_str(), 0700) != 0 ||
      ::mkdir((temp->path() + "/home/.povray").c_str(), 0700) != 0 ||
      ::mkdir((temp->path() + "/home/.povray/3.7").c_str(), 0700) != 0 ||
      !write_file(temp->path() + "/home/.povray/3.7/povray.conf", "") || !write_file(temp->path() + "/scene.pov", scene)) {
    problems.add({ProblemKind::Io, "", 0, 0, "", std::string("cannot prepare a folder for POV-Ray: ") + std::strerror(errno)});
    return result;
  }
  const TempDir& dir = *temp;

  // Every option that changes the pixels is given, so that no povray.ini can: PNG,
  // no alpha, sRGB file gamma, no jitter (the same scene gives the same pixels).
  std::vector<std::string> args = {povray, "-D", "+Iscene.pov", "+Oimage.png", "+FN", "-UA", "File_Gamma=sRGB",
                                   "+W" + std::to_string(options.width), "+H" + std::to_string(options.height),
                                   "-J", "-V"};
  if (options.quality == Quality::Final) {
    // One render thread: POV-Ray 3.7's anti-aliasing (either method) gives different
    // pixels from run to run when render blocks are shared out among threads (measured:
    // 3 different images in 6 runs on 2 threads, 1 in 5 on one). Without it, as in
    // draft, threads do not change the pixels.
    args.insert(args.end(), {"+Q9", "+A0.05", "+AM2", "+R3", "+WT1"});
  } else {
    args.insert(args.end(), {"+Q8", "-A"});
  }
  std::vector<char*> argv;
  for (std::string& a : args) argv.push_back(a.data());
  argv.push_back(nullptr);
  // A clean environment: POVINI or a user's POV-Ray settings must not change a render.
  std::vector<std::string> env = {"HOME=" + dir.path() + "/home", "PATH=/usr/local/bin:/usr/bin:/bin", "LC_ALL=C"};
  std::vector<char*> envp;
  for (std::string& e : env) envp.push_back(e.data());
  envp.push_back(nullptr);

  const auto started = std::chrono::steady_clock::now();
  const pid_t pid = ::fork();
  if (pid < 0) {
    problems.add({ProblemKind::Io, "", 0, 0, "", std::string("cannot start POV-Ray: ") + std::strerror(errno)});
    return result;
  }
  if (pid == 0) {
    // The child: into the folder, its log to a file, then POV-Ray, dying with orchidc.
    // Only async-signal-safe calls between fork and exec.
    ::prctl(PR_SET_PDEATHSIG, SIGKILL);
    if (::chdir(dir.path().c_str()) != 0) ::_exit(127);
    const int log = ::open("log.txt", O_WRONLY | O_CREAT | O_TRUNC, 0600);
    const int null = ::open("/dev/null", O_RDONLY);
    if (log < 0 || null < 0) ::_exit(127);
    ::dup2(null, 0);
    ::dup2(log, 1);
    ::dup2(log, 2);
    ::execve(povray.c_str(), argv.data(), envp.data());
    ::_exit(127);
  }
  int status = 0;
  bool timed_out = false;
  for (;;) {
    const pid_t done = ::waitpid(pid, &status, WNOHANG);
    if (done == pid) break;
    if (done < 0 && errno != EINTR) break;
    const double elapsed = std::chrono::duration<double>(std::chrono::steady_clock::now() - started).count();
    if (elapsed > options.timeout_seconds) {
      ::kill(pid, SIGKILL);
      ::waitpid(pid, &status, 0);
      timed_out = true;
      break;
    }
    std::this_thread::sleep_for(std::chrono::milliseconds(5));
  }
  result.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - started).count();

  const std::string log = read_file(dir.path() + "/log.txt");
  result.warnings = notable_lines(log, false);
  const bool exited_ok = !timed_out && WIFEXITED(status) && WEXITSTATUS(status) == 0;
  const std::string png = exited_ok ? read_file(dir.path() + "/image.png") : "";
  if (!exited_ok || png.size() < 8) {
    char limit[32];
    std::snprintf(limit, sizeof limit, "%g", options.timeout_seconds);
    std::string why = timed_out ? std::string("POV-Ray did not finish within ") + limit + " s (--timeout)"
                      : WIFEXITED(status) && WEXITSTATUS(status) == 127 ? "POV-Ray could not be started"
                      : WIFEXITED(status) ? "POV-Ray failed (exit " + std::to_string(WEXITSTATUS(status)) + ")"
                                          : "POV-Ray was killed by signal " + std::to_string(WTERMSIG(status));
    for (const std::string& line : notable_lines(log, true)) why += "\n  " + line;
    problems.add({ProblemKind::ToolFailed, "", 0, 0, "", why});
    return result;
  }
  result.png = strip_png_metadata(png);
  return result;
}

}  // namespace orchid

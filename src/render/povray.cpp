// POV-Ray as a child process (render/child_process.h), in a folder of its own
// (render/temp_dir.h). Debian's POV-Ray complains about a missing user povray.conf
// on every run; it runs here with HOME pointing into the temporary folder, which holds
// an empty one, so nothing outside that folder is read or written.
#include "render/povray.h"

#include <sys/resource.h>
#include <sys/stat.h>
#include <unistd.h>

#include <csignal>

#include <cerrno>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <optional>
#include <sstream>

#include "base/errno_text.h"
#include "render/child_process.h"
#include "render/png_chunks.h"
#include "render/temp_dir.h"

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

namespace {

// Every option that changes the pixels is given, so that no povray.ini can: PNG, no
// alpha, sRGB file gamma, no jitter (the same scene gives the same pixels).
std::vector<std::string> povray_arguments(const std::string& povray, const RenderOptions& options) {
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
  return args;
}

// A folder for one render: the scene, and a HOME with an empty povray.conf.
std::optional<TempDir> prepare_folder(const std::string& scene) {
  std::optional<TempDir> temp = TempDir::make("orchidc-render");
  if (!temp || ::mkdir((temp->path() + "/home").c_str(), 0700) != 0 ||
      ::mkdir((temp->path() + "/home/.povray").c_str(), 0700) != 0 ||
      ::mkdir((temp->path() + "/home/.povray/3.7").c_str(), 0700) != 0 ||
      !write_file(temp->path() + "/home/.povray/3.7/povray.conf", "") || !write_file(temp->path() + "/scene.pov", scene)) {
    const int why = errno;  // removing the folder must not change the reason
    temp.reset();
    errno = why;
    return std::nullopt;
  }
  return temp;
}

// Why a render gave no image, with the lines of POV-Ray's log that say so.
std::string failure(const ChildExit& exit, const RenderOptions& options, const std::string& log) {
  char limit[32];
  std::snprintf(limit, sizeof limit, "%g", options.timeout_seconds);
  std::string why = exit.timed_out      ? std::string("POV-Ray did not finish within ") + limit + " s (--timeout)"
                    : exit.not_started() ? "POV-Ray could not be started"
                    : exit.exited        ? "POV-Ray failed (exit " + std::to_string(exit.code) + ")"
                                         : "POV-Ray was killed by signal " + std::to_string(exit.signal);
  for (const std::string& line : notable_lines(log, true)) why += "\n  " + line;
  return why;
}

// Whether a file of `bytes` has reached the file-size limit (ulimit -f): then a PNG cut
// short was cut by the limit, not by a broken POV-Ray.
bool at_file_size_limit(std::size_t bytes) {
  rlimit limit{};
  return ::getrlimit(RLIMIT_FSIZE, &limit) == 0 && limit.rlim_cur != RLIM_INFINITY && bytes >= limit.rlim_cur;
}

// The image POV-Ray left, if it is the one asked for; else a problem saying why not: a
// file-size limit is an I/O error (exit 74), anything else a failed tool (exit 70).
std::optional<std::string> checked_image(const std::string& png, const RenderOptions& options, Problems& problems) {
  const std::string defect = png_defect(png, options.width, options.height);
  if (defect.empty()) return png;
  if (at_file_size_limit(png.size()))
    problems.add({ProblemKind::Io, "", 0, 0, "",
                  "POV-Ray's image was cut short: the file-size limit (ulimit -f) was reached"});
  else
    problems.add({ProblemKind::ToolFailed, "", 0, 0, "",
                  "POV-Ray exited 0 but its image.png is not a " + std::to_string(options.width) + " x " +
                      std::to_string(options.height) + " PNG: " + defect});
  return std::nullopt;
}

}  // namespace

RenderResult render_pov(const std::string& scene, const RenderOptions& options, Problems& problems) {
  RenderResult result;
  const std::optional<std::string> povray = find_povray();
  if (!povray) {
    const char* env = std::getenv("ORCHID_POVRAY");
    problems.add({ProblemKind::MissingTool, "", 0, 0, "",
                  env && *env ? std::string("ORCHID_POVRAY names '") + env + "', which is not an executable program"
                              : "POV-Ray is not installed (no 'povray' on PATH, and ORCHID_POVRAY is not set); "
                                "on Debian: apt-get install povray"});
    return result;
  }
  const std::optional<TempDir> dir = prepare_folder(scene);
  if (!dir) {
    problems.add({ProblemKind::Io, "", 0, 0, "", "cannot prepare a folder for POV-Ray: " + errno_text(errno)});
    return result;
  }
  ChildRun run;
  run.argv = povray_arguments(*povray, options);
  // A clean environment: POVINI or a user's POV-Ray settings must not change a render.
  run.env = {"HOME=" + dir->path() + "/home", "PATH=/usr/local/bin:/usr/bin:/bin", "LC_ALL=C"};
  run.folder = dir->path();
  run.timeout_seconds = options.timeout_seconds;
  const std::optional<ChildExit> exit = run_child(run);
  if (!exit) {
    problems.add({ProblemKind::Io, "", 0, 0, "", std::string("cannot start POV-Ray: ") + std::strerror(errno)});
    return result;
  }
  result.seconds = exit->seconds;
  const std::string log = read_file(dir->path() + "/" + run.log);
  result.warnings = notable_lines(log, false);
  if (!exit->exited && !exit->timed_out && exit->signal == SIGXFSZ) {
    problems.add({ProblemKind::Io, "", 0, 0, "", "POV-Ray was stopped: the file-size limit (ulimit -f) was reached"});
    return result;
  }
  if (!exit->ok()) {
    problems.add({ProblemKind::ToolFailed, "", 0, 0, "", failure(*exit, options, log)});
    return result;
  }
  const std::optional<std::string> png = checked_image(read_file(dir->path() + "/image.png"), options, problems);
  if (png) result.png = strip_png_metadata(*png);
  return result;
}

}  // namespace orchid

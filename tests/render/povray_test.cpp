// Running POV-Ray: the program found on PATH or named by ORCHID_POVRAY, run with an
// argument vector (no shell) in a folder of its own, its failures and time limit turned
// into problems. A stand-in program records what it was given; the last test renders
// with the real POV-Ray when it is installed.
#include "render/povray.h"

#include <gtest/gtest.h>
#include <sys/stat.h>
#include <unistd.h>

#include <algorithm>
#include <cstdint>
#include <cstdlib>
#include <filesystem>
#include <optional>
#include <sstream>
#include <string>
#include <vector>

#include "scratch_dir.h"

namespace orchid {
namespace {

// Sets (or with nullptr unsets) an environment variable for one test.
class ScopedEnv {
 public:
  ScopedEnv(const char* name, const char* value) : name_(name) {
    if (const char* old = std::getenv(name)) old_ = old;
    if (value)
      ::setenv(name, value, 1);
    else
      ::unsetenv(name);
  }
  ~ScopedEnv() {
    if (old_)
      ::setenv(name_.c_str(), old_->c_str(), 1);
    else
      ::unsetenv(name_.c_str());
  }
  ScopedEnv(const ScopedEnv&) = delete;
  ScopedEnv& operator=(const ScopedEnv&) = delete;

 private:
  std::string name_;
  std::optional<std::string> old_;
};

std::vector<std::string> lines(const std::string& text) {
  std::vector<std::string> out;
  std::istringstream in(text);
  for (std::string line; std::getline(in, line);) out.push_back(line);
  return out;
}

using test::read_file;
using Scratch = test::ScratchDir;

// An executable shell script `name` in `dir` with `body`, as a stand-in for POV-Ray.
std::string program(const Scratch& dir, const std::string& name, const std::string& body) {
  const std::string file = dir.write(name, "#!/bin/sh\n" + body);
  ::chmod(file.c_str(), 0755);
  return file;
}

// One problem, of `kind`, saying `message`.
void expect_one_problem(const Problems& problems, ProblemKind kind, const std::string& message) {
  ASSERT_EQ(problems.list().size(), 1u);
  EXPECT_EQ(problems.list()[0].kind, kind);
  EXPECT_EQ(problems.list()[0].message, message);
}

std::string be32(std::uint32_t n) {
  return {static_cast<char>(n >> 24), static_cast<char>(n >> 16), static_cast<char>(n >> 8), static_cast<char>(n)};
}

// A chunk with its CRC (PNG specification, annex D), as render_pov checks it.
std::string chunk(const std::string& type, const std::string& data) {
  std::uint32_t c = 0xffffffffu;
  for (const char ch : type + data) {
    c ^= static_cast<unsigned char>(ch);
    for (int k = 0; k < 8; ++k) c = c & 1 ? 0xedb88320u ^ (c >> 1) : c >> 1;
  }
  return be32(static_cast<std::uint32_t>(data.size())) + type + data + be32(c ^ 0xffffffffu);
}

// A whole PNG as far as its chunks go (the pixels are not decoded), with `extra` chunks
// after its header.
std::string png_of(std::uint32_t width, std::uint32_t height, const std::string& extra = "") {
  return std::string("\x89PNG\r\n\x1a\n", 8) + chunk("IHDR", be32(width) + be32(height) + std::string("\x08\x02\0\0\0", 5)) +
         extra + chunk("IDAT", "pixels") + chunk("IEND", "");
}

// A stand-in that records its arguments, folder, HOME, environment and scene into the
// scratch folder, and gives `image` as its image.png.
std::string recording_povray(const Scratch& s, const std::string& image = png_of(800, 600)) {
  s.write("image", image);
  const std::string to = " > '" + s.path() + "/";
  return program(s, "povray",
                 "for a in \"$0\" \"$@\"; do printf '%s\\n' \"$a\"; done" + to + "argv'\n" + "pwd" + to + "cwd'\n" +
                     "printf '%s\\n' \"$HOME\"" + to + "home'\n" + "env" + to + "env'\n" + "cp scene.pov '" + s.path() +
                     "/scene'\n" + "cp '" + s.path() + "/image' image.png\n");
}

const std::string kScene = "// a scene\n#declare X = \"$(touch pwned) `id` ; rm -rf /\";\n";

TEST(FindPovray, UsesOrchidPovrayWhenSet) {
  Scratch s("povray_test");
  const std::string fake = recording_povray(s);
  ScopedEnv env("ORCHID_POVRAY", fake.c_str());
  EXPECT_EQ(find_povray(), fake);
}

TEST(FindPovray, FindsNothingOnAnEmptyPath) {
  ScopedEnv unset("ORCHID_POVRAY", nullptr);
  ScopedEnv path("PATH", "");
  EXPECT_EQ(find_povray(), std::nullopt);
}

TEST(FindPovray, SearchesEachFolderOfPath) {
  Scratch s("povray_test");
  recording_povray(s);
  ScopedEnv unset("ORCHID_POVRAY", nullptr);
  const std::string path = "/nonexistent-folder::" + s.path();
  ScopedEnv search("PATH", path.c_str());
  EXPECT_EQ(find_povray(), s.path() + "/povray");
}

TEST(RenderPov, IsAMissingToolWithoutPovrayOnPath) {
  ScopedEnv unset("ORCHID_POVRAY", nullptr);
  ScopedEnv path("PATH", "");
  Problems problems;
  const RenderResult r = render_pov(kScene, {}, problems);
  EXPECT_FALSE(r.png.has_value());
  expect_one_problem(
      problems, ProblemKind::MissingTool,
      "POV-Ray is not installed (no 'povray' on PATH, and ORCHID_POVRAY is not set); on Debian: apt-get install "
      "povray");
}

TEST(RenderPov, IsAMissingToolWhenOrchidPovrayNamesNoProgram) {
  Scratch s("povray_test");
  const std::string none = s.path() + "/no-povray-here";
  ScopedEnv env("ORCHID_POVRAY", none.c_str());
  Problems problems;
  EXPECT_FALSE(render_pov(kScene, {}, problems).png.has_value());
  expect_one_problem(problems, ProblemKind::MissingTool,
                     "ORCHID_POVRAY names '" + none + "', which is not an executable program");
}

TEST(RenderPov, RunsPovrayWithAnArgumentVectorAndNoShell) {
  Scratch s("povray_test");
  const std::string fake = recording_povray(s, png_of(64, 48));
  ScopedEnv env("ORCHID_POVRAY", fake.c_str());
  RenderOptions options;
  options.width = 64, options.height = 48, options.quality = Quality::Draft;
  Problems problems;
  const RenderResult r = render_pov(kScene, options, problems);
  ASSERT_TRUE(problems.empty()) << format_problem(problems.list()[0]);
  // Each argument arrives whole, as given: no shell split or expanded them.
  EXPECT_EQ(lines(read_file(s.path() + "/argv")),
            (std::vector<std::string>{fake, "-D", "+Iscene.pov", "+Oimage.png", "+FN", "-UA", "File_Gamma=sRGB", "+W64",
                                      "+H48", "-J", "-V", "+Q8", "-A"}));
  // The scene is a file, not an argument; its shell-like text ran nothing.
  EXPECT_EQ(read_file(s.path() + "/scene"), kScene);
  EXPECT_FALSE(std::filesystem::exists(s.path() + "/pwned"));
  ASSERT_TRUE(r.png.has_value());
  EXPECT_EQ(*r.png, png_of(64, 48));
}

TEST(RenderPov, AnImageThatIsNotThePngAskedForIsAToolFailure) {
  Scratch s("povray_test");
  ScopedEnv env("ORCHID_POVRAY", recording_povray(s, "not really a png, though long enough").c_str());
  Problems problems;
  EXPECT_FALSE(render_pov(kScene, {}, problems).png.has_value());
  expect_one_problem(problems, ProblemKind::ToolFailed,
                     "POV-Ray exited 0 but its image.png is not a 800 x 600 PNG: it does not start with the PNG signature");
  Scratch t("povray_test");
  ScopedEnv other("ORCHID_POVRAY", recording_povray(t, png_of(640, 480)).c_str());
  Problems wrong_size;
  EXPECT_FALSE(render_pov(kScene, {}, wrong_size).png.has_value());
  expect_one_problem(wrong_size, ProblemKind::ToolFailed,
                     "POV-Ray exited 0 but its image.png is not a 800 x 600 PNG: it is 640 x 480 pixels, not 800 x 600");
}

// The problems of a render by a stand-in POV-Ray running `body`, which gives no image.
Problems problems_of_povray(const std::string& body) {
  Scratch s("povray_test");
  ScopedEnv env("ORCHID_POVRAY", program(s, "povray", body).c_str());
  Problems problems;
  EXPECT_FALSE(render_pov(kScene, {}, problems).png.has_value());
  return problems;
}

TEST(RenderPov, APovrayKilledByTheFileSizeLimitIsAnIoError) {
  expect_one_problem(problems_of_povray("kill -XFSZ $$\n"), ProblemKind::Io,
                     "POV-Ray was stopped: the file-size limit (ulimit -f) was reached");
}

TEST(RenderPov, RendersFinalQualityOnOneThreadWithAntiAliasing) {
  Scratch s("povray_test");
  const std::string fake = recording_povray(s);
  ScopedEnv env("ORCHID_POVRAY", fake.c_str());
  Problems problems;
  render_pov(kScene, {}, problems);  // final quality, 800 x 600
  const std::vector<std::string> argv = lines(read_file(s.path() + "/argv"));
  ASSERT_GE(argv.size(), 5u);
  EXPECT_EQ(std::vector<std::string>(argv.end() - 5, argv.end()),
            (std::vector<std::string>{"+Q9", "+A0.05", "+AM2", "+R3", "+WT1"}));
  EXPECT_NE(std::find(argv.begin(), argv.end(), "+W800"), argv.end());
  EXPECT_NE(std::find(argv.begin(), argv.end(), "+H600"), argv.end());
}

TEST(RenderPov, RunsInAFolderOfItsOwnWithACleanEnvironmentAndRemovesIt) {
  Scratch s("povray_test");
  const std::string fake = recording_povray(s);
  ScopedEnv env("ORCHID_POVRAY", fake.c_str());
  ScopedEnv povini("POVINI", "/somewhere/povray.ini");
  Problems problems;
  render_pov(kScene, {}, problems);
  ASSERT_TRUE(problems.empty());
  const std::string cwd = lines(read_file(s.path() + "/cwd")).at(0);
  const std::string home = lines(read_file(s.path() + "/home")).at(0);
  EXPECT_EQ(home, cwd + "/home");
  EXPECT_NE(cwd.find("orchidc-render-"), std::string::npos) << cwd;
  EXPECT_FALSE(std::filesystem::exists(cwd));  // removed afterwards, with all in it
  const std::string environment = read_file(s.path() + "/env");
  EXPECT_EQ(environment.find("POVINI"), std::string::npos);
  EXPECT_NE(environment.find("LC_ALL=C\n"), std::string::npos);
}

TEST(RenderPov, StripsTheRenderDateFromThePng) {
  Scratch s("povray_test");
  const std::string fake = recording_povray(s, png_of(800, 600, chunk("tIME", "1234567")));
  ScopedEnv env("ORCHID_POVRAY", fake.c_str());
  Problems problems;
  const RenderResult r = render_pov(kScene, {}, problems);
  ASSERT_TRUE(r.png.has_value());
  EXPECT_EQ(*r.png, png_of(800, 600));
}

TEST(RenderPov, AFailedRenderIsAToolFailureWithPovraysReasons) {
  Scratch s("povray_test");
  const std::string fake = program(s, "povray",
                                   "echo 'Warning: a warning'\n"
                                   "echo 'scene.pov:2: Parse Error: Expected object, } found instead'\n"
                                   "echo '  and a wrapped line'\n"
                                   "echo 'Rendering nothing'\n"
                                   "exit 3\n");
  ScopedEnv env("ORCHID_POVRAY", fake.c_str());
  Problems problems;
  const RenderResult r = render_pov(kScene, {}, problems);
  EXPECT_FALSE(r.png.has_value());
  expect_one_problem(problems, ProblemKind::ToolFailed,
                     "POV-Ray failed (exit 3)\n  Warning: a warning\n"
                     "  scene.pov:2: Parse Error: Expected object, } found instead and a wrapped line");
  EXPECT_EQ(r.warnings, std::vector<std::string>{"Warning: a warning"});  // kept for the caller even so
}

TEST(RenderPov, NoImageIsAToolFailure) {
  expect_one_problem(problems_of_povray("exit 0\n"), ProblemKind::ToolFailed,
                     "POV-Ray exited 0 but its image.png is not a 800 x 600 PNG: it is empty");
}

TEST(RenderPov, StopsARenderThatRunsOverItsTime) {
  Scratch s("povray_test");
  const std::string fake = program(s, "povray", "exec sleep 30\n");
  ScopedEnv env("ORCHID_POVRAY", fake.c_str());
  RenderOptions options;
  options.timeout_seconds = 0.2;
  Problems problems;
  const RenderResult r = render_pov(kScene, options, problems);
  EXPECT_FALSE(r.png.has_value());
  EXPECT_LT(r.seconds, 10.0);
  expect_one_problem(problems, ProblemKind::ToolFailed, "POV-Ray did not finish within 0.2 s (--timeout)");
}

std::uint32_t big_endian(const std::string& bytes, std::size_t at) {
  std::uint32_t v = 0;
  for (std::size_t i = 0; i < 4; ++i) v = v << 8 | static_cast<unsigned char>(bytes[at + i]);
  return v;
}

TEST(RenderPov, RendersATinySceneWithTheRealPovray) {
  ScopedEnv unset("ORCHID_POVRAY", nullptr);
  if (!find_povray()) GTEST_SKIP() << "POV-Ray is not installed";
  const std::string scene =
      "#version 3.7;\nglobal_settings { assumed_gamma 1.0 }\n"
      "camera { location <0, 0, -3> look_at <0, 0, 0> }\n"
      "light_source { <2, 4, -3> color rgb 1 }\n"
      "sphere { <0, 0, 0>, 1 pigment { color rgb <1, 0, 0> } }\n";
  RenderOptions options;
  options.width = 32, options.height = 24, options.quality = Quality::Draft, options.timeout_seconds = 60;
  Problems problems;
  const RenderResult r = render_pov(scene, options, problems);
  ASSERT_TRUE(problems.empty()) << format_problem(problems.list()[0]);
  ASSERT_TRUE(r.png.has_value());
  ASSERT_GT(r.png->size(), 33u);
  EXPECT_EQ(r.png->substr(0, 8), std::string("\x89PNG\r\n\x1a\n", 8));
  EXPECT_EQ(r.png->substr(12, 4), "IHDR");
  EXPECT_EQ(big_endian(*r.png, 16), 32u);  // width
  EXPECT_EQ(big_endian(*r.png, 20), 24u);  // height
  EXPECT_EQ(r.png->find("tIME"), std::string::npos);
  EXPECT_EQ(r.png->find("tEXt"), std::string::npos);
  EXPECT_GT(r.seconds, 0.0);
  // The same scene gives the same bytes.
  const RenderResult again = render_pov(scene, options, problems);
  ASSERT_TRUE(again.png.has_value());
  EXPECT_EQ(*again.png, *r.png);
}

}  // namespace
}  // namespace orchid

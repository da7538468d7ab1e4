#include "export/output_file.h"

#include <gtest/gtest.h>

#include <dirent.h>
#include <sys/resource.h>
#include <sys/stat.h>
#include <sys/wait.h>
#include <unistd.h>

#include <csignal>

#include <cstdlib>
#include <fstream>
#include <sstream>

namespace orchid {
namespace {

class OutputSetTest : public ::testing::Test {
 protected:
  void SetUp() override {
    char tmpl[] = "/tmp/orchid-output-XXXXXX";
    dir_ = mkdtemp(tmpl);
  }
  void TearDown() override { std::system(("rm -rf '" + dir_ + "'").c_str()); }
  std::string read(const std::string& path) {
    std::ifstream in(path);
    std::stringstream s;
    s << in.rdbuf();
    return s.str();
  }
  int entries() {
    int n = 0;
    DIR* d = opendir(dir_.c_str());
    while (dirent* e = readdir(d)) n += e->d_name[0] != '.' || (e->d_name[1] && e->d_name[1] != '.');
    closedir(d);
    return n;
  }
  std::string dir_;
};

TEST_F(OutputSetTest, WritesNothingUntilCommitted) {
  Problems problems;
  {
    OutputSet files;
    ASSERT_TRUE(files.stage(dir_ + "/a.gltf", "new", problems));
    EXPECT_EQ(entries(), 1);  // only the temporary
  }
  EXPECT_EQ(entries(), 0);  // dropped without a commit: the temporary is gone too
}

TEST_F(OutputSetTest, ReplacesTheOldFileOnlyOnCommit) {
  std::ofstream(dir_ + "/a.gltf") << "old";
  Problems problems;
  OutputSet files;
  ASSERT_TRUE(files.stage(dir_ + "/a.gltf", "new", problems));
  EXPECT_EQ(read(dir_ + "/a.gltf"), "old");
  ASSERT_TRUE(files.commit(problems));
  EXPECT_EQ(read(dir_ + "/a.gltf"), "new");
  EXPECT_EQ(entries(), 1);
}

TEST_F(OutputSetTest, ReportsAMissingFolderAsCannotCreate) {
  Problems problems;
  OutputSet files;
  EXPECT_FALSE(files.stage(dir_ + "/no/such/a.gltf", "x", problems));
  EXPECT_EQ(problems.worst(), ProblemKind::CannotCreate);
}

TEST_F(OutputSetTest, RefusesToReplaceAFolder) {
  Problems problems;
  OutputSet files;
  EXPECT_FALSE(files.stage(dir_, "x", problems));
  EXPECT_EQ(problems.worst(), ProblemKind::CannotCreate);
}

TEST_F(OutputSetTest, PutsBackWhatItReplacedWhenALaterRenameFails) {
  std::ofstream(dir_ + "/a.gltf") << "old";
  Problems problems;
  OutputSet files;
  ASSERT_TRUE(files.stage(dir_ + "/a.gltf", "new", problems));
  ASSERT_TRUE(files.stage(dir_ + "/b.gltf", "new", problems));
  ASSERT_EQ(mkdir((dir_ + "/b.gltf").c_str(), 0755), 0);  // b's rename will now fail
  EXPECT_FALSE(files.commit(problems));
  EXPECT_EQ(problems.worst(), ProblemKind::Io);
  EXPECT_EQ(read(dir_ + "/a.gltf"), "old");
  EXPECT_EQ(entries(), 2);  // a.gltf and the folder b.gltf: no temporaries, no backups
}

TEST_F(OutputSetTest, StagesAnyNameTheFileSystemAllowsUnderAShortName) {
  const std::string name = std::string(250, 'n') + ".gltf";  // 255 bytes, NAME_MAX
  Problems problems;
  OutputSet files;
  ASSERT_TRUE(files.stage(dir_ + "/" + name, "new", problems)) << format_problem(problems.list().front());
  DIR* d = opendir(dir_.c_str());
  std::string staged;
  while (dirent* e = readdir(d))
    if (std::string(e->d_name).size() > 2) staged = e->d_name;
  closedir(d);
  EXPECT_EQ(staged.rfind(".orchidc-", 0), 0u) << staged;
  EXPECT_EQ(staged.size(), 15u);
  ASSERT_TRUE(files.commit(problems));
  EXPECT_EQ(read(dir_ + "/" + name), "new");
  EXPECT_EQ(entries(), 1);
}

TEST_F(OutputSetTest, SaysAFileSizeLimitWasReachedAndLeavesNothing) {
  // In a child, so the limit and SIGXFSZ ignored stay there.
  const pid_t pid = fork();
  ASSERT_GE(pid, 0);
  if (pid == 0) {
    signal(SIGXFSZ, SIG_IGN);
    const rlimit limit{1000, 1000};
    setrlimit(RLIMIT_FSIZE, &limit);
    Problems problems;
    OutputSet files;
    const bool staged = files.stage(dir_ + "/a.glb", std::string(5000, 'x'), problems);
    const bool said = !problems.empty() && problems.worst() == ProblemKind::Io &&
                      problems.list().front().message.find("file-size limit") != std::string::npos;
    files.discard();
    _exit(!staged && said && entries() == 0 ? 0 : 1);
  }
  int status = 0;
  waitpid(pid, &status, 0);
  EXPECT_TRUE(WIFEXITED(status) && WEXITSTATUS(status) == 0);
}

}  // namespace
}  // namespace orchid

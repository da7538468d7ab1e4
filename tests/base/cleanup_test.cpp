#include "base/cleanup.h"

#include <gtest/gtest.h>

#include <sys/stat.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cerrno>
#include <csignal>
#include <filesystem>
#include <fstream>
#include <string>

namespace orchid {
namespace {

namespace fs = std::filesystem;

// run_on_signal acts once per process, as a dying one would: each test runs it in a
// child and looks at what the child left.
template <class Body>
void in_child(Body body) {
  const pid_t pid = fork();
  ASSERT_GE(pid, 0);
  if (pid == 0) {
    body();
    _exit(0);
  }
  int status = 0;
  waitpid(pid, &status, 0);
  ASSERT_TRUE(WIFEXITED(status) && WEXITSTATUS(status) == 0);
}

class CleanupTest : public ::testing::Test {
 protected:
  void SetUp() override {
    char tmpl[] = "/tmp/orchid-cleanup-XXXXXX";
    dir_ = mkdtemp(tmpl);
  }
  void TearDown() override { fs::remove_all(dir_); }
  std::string dir_;
};

TEST_F(CleanupTest, UnlinksTheRegisteredFilesAndNotTheForgottenOnes) {
  std::ofstream(dir_ + "/staged") << "x";
  std::ofstream(dir_ + "/committed") << "x";
  in_child([&] {
    cleanup::add_file((dir_ + "/staged").c_str());
    cleanup::forget(cleanup::add_file((dir_ + "/committed").c_str()));
    cleanup::run_on_signal();
  });
  EXPECT_FALSE(fs::exists(dir_ + "/staged"));
  EXPECT_TRUE(fs::exists(dir_ + "/committed"));
}

TEST_F(CleanupTest, RemovesAFolderWithWhateverWasWrittenInIt) {
  const std::string folder = dir_ + "/orchidc-render-x";
  fs::create_directories(folder + "/home/.povray/3.7");
  std::ofstream(folder + "/home/.povray/3.7/povray.conf") << "";
  std::ofstream(folder + "/image.png") << "partial";
  for (int i = 0; i < 300; ++i) std::ofstream(folder + "/many-" + std::string(40, 'f') + std::to_string(i)) << i;
  fs::create_directory_symlink(dir_, folder + "/escape");  // removed, not followed
  std::ofstream(dir_ + "/outside") << "kept";
  in_child([&] {
    cleanup::add_folder(folder.c_str());
    cleanup::run_on_signal();
  });
  EXPECT_FALSE(fs::exists(folder));
  EXPECT_TRUE(fs::exists(dir_ + "/outside"));
}

TEST_F(CleanupTest, KillsTheChildAndItsGroupFirst) {
  in_child([&] {
    const pid_t pid = fork();
    if (pid == 0) {
      setpgid(0, 0);
      execl("/bin/sleep", "sleep", "60", static_cast<char*>(nullptr));
      _exit(127);
    }
    setpgid(pid, pid);
    cleanup::set_child(pid);
    cleanup::run_on_signal();  // kills and reaps it: no zombie, no process
    if (kill(pid, 0) == 0 || errno != ESRCH) _exit(1);
  });
}

TEST_F(CleanupTest, SaysWhenEverySlotIsTaken) {
  in_child([&] {
    for (std::size_t i = 0; i < cleanup::kSlots; ++i)
      if (cleanup::add_file("/nonexistent/x") < 0) _exit(1);
    if (cleanup::add_file("/nonexistent/x") != -1) _exit(2);
    if (cleanup::add_file(std::string(5000, 'x').c_str()) != -1) _exit(3);
  });
}

TEST(SignalBlock, HoldsASignalUntilItEnds) {
  in_child([] {
    signal(SIGUSR1, [](int) { _exit(0); });
    {
      const cleanup::SignalBlock block;
      raise(SIGUSR1);  // held
    }
    _exit(4);  // not reached: delivered when the block ended
  });
}

}  // namespace
}  // namespace orchid

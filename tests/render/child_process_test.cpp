#include "render/child_process.h"

#include <gtest/gtest.h>

#include <optional>
#include <string>

#include "render/temp_dir.h"
#include "scratch_dir.h"

namespace orchid {
namespace {

ChildRun shell(const std::string& folder, const std::string& script) {
  ChildRun run;
  run.argv = {"/bin/sh", "-c", script};
  run.env = {"ORCHID_TEST=seen", "PATH=/usr/bin:/bin"};
  run.folder = folder;
  return run;
}

// Each test runs its child in a folder of its own.
class RunChild : public testing::Test {
 protected:
  void SetUp() override { ASSERT_TRUE(dir_); }
  const std::string& folder() const { return dir_->path(); }

 private:
  std::optional<TempDir> dir_ = TempDir::make("orchidc-test");
};

TEST_F(RunChild, RunsInItsFolderWithItsOwnEnvironmentAndLogsBothStreams) {
  const auto exit = run_child(shell(folder(), "pwd; echo \"$ORCHID_TEST ${HOME:-no-home}\"; echo oops >&2"));
  ASSERT_TRUE(exit);
  EXPECT_TRUE(exit->ok());
  EXPECT_EQ(test::read_file(folder() + "/log.txt"), folder() + "\nseen no-home\noops\n");
}

TEST_F(RunChild, ReadsNothingFromStandardInput) {
  const auto exit = run_child(shell(folder(), "cat; echo done"));
  ASSERT_TRUE(exit);
  EXPECT_TRUE(exit->ok());
  EXPECT_EQ(test::read_file(folder() + "/log.txt"), "done\n");
}

TEST_F(RunChild, ReportsTheExitCode) {
  const auto exit = run_child(shell(folder(), "exit 3"));
  ASSERT_TRUE(exit);
  EXPECT_FALSE(exit->ok());
  EXPECT_TRUE(exit->exited);
  EXPECT_EQ(exit->code, 3);
  EXPECT_FALSE(exit->timed_out);
}

TEST_F(RunChild, ReportsTheSignalThatKilledIt) {
  const auto exit = run_child(shell(folder(), "kill -TERM $$"));
  ASSERT_TRUE(exit);
  EXPECT_FALSE(exit->exited);
  EXPECT_EQ(exit->signal, 15);
}

TEST_F(RunChild, KillsAChildPastItsTimeout) {
  ChildRun run = shell(folder(), "exec sleep 30");
  run.timeout_seconds = 0.2;
  const auto exit = run_child(run);
  ASSERT_TRUE(exit);
  EXPECT_TRUE(exit->timed_out);
  EXPECT_FALSE(exit->ok());
  EXPECT_LT(exit->seconds, 20);  // not the 30 s it asked for
}

TEST_F(RunChild, AMissingProgramOrFolderIsNotStarted) {
  ChildRun run = shell(folder(), "true");
  run.argv[0] = folder() + "/no-such-program";
  auto exit = run_child(run);
  ASSERT_TRUE(exit);
  EXPECT_TRUE(exit->not_started());
  run = shell(folder() + "/no-such-folder", "true");
  exit = run_child(run);
  ASSERT_TRUE(exit);
  EXPECT_TRUE(exit->not_started());
}

}  // namespace
}  // namespace orchid

#include "export/output_file.h"

#include <gtest/gtest.h>

#include <dirent.h>
#include <sys/stat.h>
#include <unistd.h>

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

}  // namespace
}  // namespace orchid

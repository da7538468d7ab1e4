// The one door for input files (issue 10): regular files only, never a blocking open,
// the size checked before a byte is read; names inside an input kept in its folder.
#include "base/input_file.h"

#include <gtest/gtest.h>
#include <sys/stat.h>
#include <unistd.h>

#include <string>

#include "scratch_dir.h"

namespace orchid {
namespace {

TEST(ReadInputFile, ReadsARegularFileWhole) {
  test::ScratchDir dir("input_file");
  const std::string path = dir.write("a.json", std::string("{}\0x", 4));
  Problems problems;
  EXPECT_EQ(read_input_file(path, 4, problems), std::string("{}\0x", 4));
  EXPECT_TRUE(problems.empty());
}

TEST(ReadInputFile, RefusesAFifoWithNoWriterAtOnce) {
  test::ScratchDir dir("input_file");
  const std::string fifo = dir.file("doc.json");
  ASSERT_EQ(::mkfifo(fifo.c_str(), 0600), 0);
  Problems problems;
  EXPECT_FALSE(read_input_file(fifo, 1024, problems));  // on main this blocked for ever
  ASSERT_EQ(problems.size(), 1u);
  EXPECT_EQ(problems.list()[0].kind, ProblemKind::CannotOpen);
  EXPECT_EQ(format_problem(problems.list()[0]), fifo + ": error: cannot open: not a regular file");
}

TEST(ReadInputFile, RefusesFoldersAndDevices) {
  for (const char* path : {"/tmp", "/dev/zero", "/dev/null"}) {
    Problems problems;
    EXPECT_FALSE(read_input_file(path, 1024, problems)) << path;
    ASSERT_EQ(problems.size(), 1u);
    EXPECT_EQ(problems.list()[0].message, "cannot open: not a regular file");
  }
}

TEST(ReadInputFile, RefusesAFileOverTheLimitWithItsSizeAndTheLimit) {
  test::ScratchDir dir("input_file");
  const std::string path = dir.write("big.json", std::string(1000, ' '));
  Problems problems;
  EXPECT_FALSE(read_input_file(path, 999, problems));
  ASSERT_EQ(problems.size(), 1u);
  EXPECT_EQ(problems.list()[0].kind, ProblemKind::BadInput);
  EXPECT_EQ(problems.list()[0].message, "the file is 1000 bytes, more than the limit of 999");
}

TEST(ReadInputFile, AMissingFileCannotBeOpened) {
  Problems problems;
  EXPECT_FALSE(read_input_file("/nonexistent/x", 10, problems));
  ASSERT_EQ(problems.size(), 1u);
  EXPECT_EQ(problems.list()[0].message, "cannot open: No such file or directory");
}

TEST(FoldersOf, IsTheFilesOwnFolder) {
  EXPECT_EQ(folders_of("a.gltf").own, ".");
  EXPECT_EQ(folders_of("x/y/a.gltf").own, "x/y");
  EXPECT_EQ(folders_of("/a.gltf").own, "/");
  EXPECT_EQ(folders_of("a.gltf", {"assets"}).assets, std::vector<std::string>{"assets"});
}

class ResolveInnerName : public ::testing::Test {
 protected:
  test::ScratchDir dir{"resolve_inner"};
  test::ScratchDir other{"resolve_other"};
  InputFolders folders{dir.path(), {}};
  void SetUp() override {
    dir.write("a.bin", "a");
    ::mkdir(dir.file("sub").c_str(), 0700);
    dir.write("sub/b.bin", "b");
    other.write("c.bin", "c");
    ::symlink(other.file("c.bin").c_str(), dir.file("out.bin").c_str());
    ::symlink("sub/b.bin", dir.file("in.bin").c_str());
  }
  std::string refusal(const std::string& name) { return resolve_inner_name(name, folders).refusal; }
};

TEST_F(ResolveInnerName, FollowsNamesInsideTheFolder) {
  for (const char* name : {"a.bin", "./a.bin", "sub/b.bin", "sub//b.bin", "in.bin"}) {
    const InnerPath p = resolve_inner_name(name, folders);
    EXPECT_EQ(p.refusal, "") << name;
    EXPECT_EQ(p.path.substr(p.path.size() - 5), std::string(name).find('a') != std::string::npos ? "a.bin" : "b.bin");
  }
}

TEST_F(ResolveInnerName, RefusesNamesThatLeaveIt) {
  EXPECT_EQ(refusal(""), "is empty");
  EXPECT_EQ(refusal("/etc/passwd"), "is an absolute path; names inside an input are relative to its folder");
  EXPECT_EQ(refusal("../x"), "climbs out of its folder with '..'");
  EXPECT_EQ(refusal("sub/../a.bin"), "climbs out of its folder with '..'");
  EXPECT_EQ(refusal("."), "names a folder, not a file");
  EXPECT_EQ(refusal("./"), "names a folder, not a file");
  EXPECT_EQ(refusal("sub"), "names a folder, not a file");
  EXPECT_EQ(refusal("a.bin/"), "names a folder, not a file");
  EXPECT_EQ(refusal(std::string("a.bin\0x", 7)), "contains a control character");
  EXPECT_EQ(refusal("a\nb"), "contains a control character");
  EXPECT_EQ(refusal("out.bin"), "leads outside the input's folder (through a symbolic link)");
  EXPECT_EQ(resolve_inner_name("none.bin", folders).kind, ProblemKind::CannotOpen);
  EXPECT_EQ(resolve_inner_name("a.bin", InputFolders{}).refusal, "names a file outside this input, and none is read here");
}

TEST_F(ResolveInnerName, AnAssetsFolderLetsALinkLeadIntoIt) {
  folders.assets = {other.path()};
  EXPECT_EQ(refusal("out.bin"), "");
}

TEST(ReadInnerFile, NamesTheInputAndQuotesTheName) {
  Problems problems;
  EXPECT_FALSE(read_inner_file("../../etc/passwd", "buffer uri", {"/tmp", {}}, 100, "m.gltf", problems));
  ASSERT_EQ(problems.size(), 1u);
  EXPECT_EQ(format_problem(problems.list()[0]), "m.gltf: error: buffer uri '../../etc/passwd' climbs out of its folder with '..'");
}

TEST(PercentDecode, DecodesEscapesAndRefusesBrokenOnes) {
  EXPECT_EQ(percent_decode("a%20b%2Fc+d"), "a b/c+d");
  EXPECT_EQ(percent_decode("%2e%2e"), "..");
  EXPECT_EQ(percent_decode("a%2"), std::nullopt);
  EXPECT_EQ(percent_decode("a%zz"), std::nullopt);
}

}  // namespace
}  // namespace orchid

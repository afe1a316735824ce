// Outputs are all or nothing and their locations are checked before the work:
// a run refused for one output (a missing or read-only folder, a folder or
// device for a file, two outputs on one path, a full disk) leaves every
// existing file as it was and no temporary behind.
#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>

#include "core/error.h"
#include "file_state.h"
#include "io/atomic_file.h"
#include "io/output_location.h"
#include "motion/motion_io.h"
#include "plugin_test_support.h"
#include "run_command.h"
#include "test_paths.h"

namespace c2g2 {
namespace {

namespace fs = std::filesystem;
using test::FileSnapshot;
using test::FolderSnapshot;

test::CommandRun c2g2(const std::string& args) { return test::run_command(std::string(C2G2_CLI_PATH) + " " + args); }

// A folder with a motion to retarget and an earlier take.glb a failing run must keep.
struct RetargetFolder {
  std::string dir, motion, glb;
  explicit RetargetFolder(const std::string& tag) : dir(test::temp_dir(tag)), motion(dir + "/take.c2m"), glb(dir + "/take.glb") {
    write_motion(motion, test::generated_take());
    test::write_bytes(glb, "the previous take.glb");
    test::write_bytes(dir + "/plain_file", "not a folder");
  }
  std::string retarget(const std::string& extra) const {
    return "retarget --quiet --motion " + motion + " --out " + glb + " " + extra;
  }
};

void expect_refused(const test::CommandRun& r, const std::string& message) {
  EXPECT_EQ(r.exit_code, 1) << r.output;
  EXPECT_NE(r.output.find(message), std::string::npos) << r.output;
}

TEST(Outputs, RetargetKeepsTheGlbWhenThePreviewOrBvhFolderIsMissing) {
  const RetargetFolder f("outputs_missing_folder");
  const FileSnapshot glb(f.glb);
  const FolderSnapshot folder(f.dir);
  // A path under a regular file: missing even for root.
  expect_refused(c2g2(f.retarget("--preview " + f.dir + "/plain_file/take.png")),
                 f.dir + "/plain_file/take.png: " + f.dir + "/plain_file is not a folder");
  expect_refused(c2g2(f.retarget("--ted-bvh " + f.dir + "/absent/ted.bvh")),
                 f.dir + "/absent/ted.bvh: the folder " + f.dir + "/absent does not exist");
  EXPECT_TRUE(glb.unchanged());
  EXPECT_EQ(folder.added(), std::set<std::string>());
}

TEST(Outputs, RetargetKeepsTheGlbWhenThePreviewFolderIsReadOnly) {
  if (::geteuid() == 0) GTEST_SKIP() << "root writes into read-only folders";
  const RetargetFolder f("outputs_read_only");
  fs::create_directory(f.dir + "/locked");
  fs::permissions(f.dir + "/locked", fs::perms::owner_read | fs::perms::owner_exec);
  const FileSnapshot glb(f.glb);
  const FolderSnapshot folder(f.dir);
  expect_refused(c2g2(f.retarget("--preview " + f.dir + "/locked/take.png")), "cannot write in the folder");
  EXPECT_TRUE(glb.unchanged());
  EXPECT_EQ(folder.added(), std::set<std::string>());
  EXPECT_TRUE(fs::is_empty(f.dir + "/locked"));
  fs::permissions(f.dir + "/locked", fs::perms::owner_all);
}

TEST(Outputs, AFolderWhereAFileShouldGoIsRefused) {
  const RetargetFolder f("outputs_folder_target");
  fs::create_directory(f.dir + "/ted.bvh");
  const FileSnapshot glb(f.glb);
  expect_refused(c2g2(f.retarget("--ted-bvh " + f.dir + "/ted.bvh")), f.dir + "/ted.bvh: is a folder, expected a file");
  EXPECT_TRUE(glb.unchanged());
  EXPECT_TRUE(fs::is_empty(f.dir + "/ted.bvh"));
}

TEST(Outputs, TwoOutputsOnOneFileAreRefused) {
  const RetargetFolder f("outputs_same_path");
  fs::create_directory(f.dir + "/sub");
  const FolderSnapshot folder(f.dir);
  const std::string bvh = f.dir + "/take.bvh";
  expect_refused(c2g2("retarget --motion " + f.motion + " --out " + bvh + " --ted-bvh " + f.dir + "/sub/../take.bvh"),
                 bvh + " and " + f.dir + "/sub/../take.bvh name the same file");
  EXPECT_EQ(folder.added(), std::set<std::string>());
}

// The command line's full disk: writes beyond the file-size limit fail with
// EFBIG (SIGXFSZ ignored, as a shell's trap passes on to what it runs).
std::string with_file_size_limit(size_t bytes, const std::string& args) {
  // dash counts ulimit -f in 512-byte blocks.
  return "trap '' XFSZ; ulimit -f " + std::to_string(bytes / 512) + "; exec " + C2G2_CLI_PATH + " " + args;
}

TEST(Outputs, AFullDiskKeepsEveryEarlierOutput) {
  const RetargetFolder f("outputs_full_disk");
  const std::string bvh = f.dir + "/ted.bvh";
  test::write_bytes(bvh, "the previous ted.bvh");
  const FileSnapshot glb(f.glb), ted(bvh);
  const FolderSnapshot folder(f.dir);
  const test::CommandRun r = test::run_command(with_file_size_limit(4096, f.retarget("--ted-bvh " + bvh)));
  EXPECT_EQ(r.exit_code, 1) << r.output;
  EXPECT_NE(r.output.find("write failed: File too large"), std::string::npos) << r.output;
  EXPECT_TRUE(glb.unchanged());
  EXPECT_TRUE(ted.unchanged());
  EXPECT_EQ(folder.added(), std::set<std::string>());
}

// generate checks its outputs before it loads the model or makes speech.
TEST(Outputs, GenerateRefusesABadOutputLocationBeforeTheWork) {
  const RetargetFolder f("outputs_generate");
  const FileSnapshot glb(f.glb);
  const FolderSnapshot folder(f.dir);
  const std::string nowhere = " --model " + f.dir + "/no_model";
  expect_refused(c2g2("generate -q --text hello" + nowhere + " --out " + f.glb + " --preview " + f.dir + "/plain_file/p.png"),
                 f.dir + "/plain_file/p.png: " + f.dir + "/plain_file is not a folder");
  expect_refused(c2g2("generate -q --text hello" + nowhere + " --out " + f.dir + "/absent/take.json"),
                 f.dir + "/absent/take.json: the folder " + f.dir + "/absent does not exist");
  EXPECT_TRUE(glb.unchanged());
  EXPECT_EQ(folder.added(), std::set<std::string>());
}

TEST(Outputs, StagedFilesNotCommittedLeaveNothingBehind) {
  const std::string dir = test::temp_dir("outputs_staged");
  test::write_bytes(dir + "/a.txt", "old a");
  const FileSnapshot a(dir + "/a.txt");
  const FolderSnapshot folder(dir);
  {
    StagedFiles files;
    files.stage(dir + "/a.txt", std::string("new a"));
    files.stage(dir + "/b.txt", std::string("new b"));
    EXPECT_THROW(files.stage(dir + "/absent/c.txt", std::string("c")), Error);
  }
  EXPECT_TRUE(a.unchanged());
  EXPECT_EQ(folder.added(), std::set<std::string>());

  StagedFiles files;
  files.stage(dir + "/a.txt", std::string("new a"));
  files.stage(dir + "/b.txt", std::string("new b"));
  files.commit();
  EXPECT_EQ(read_file(dir + "/a.txt", 100), "new a");
  EXPECT_EQ(folder.added(), std::set<std::string>{"b.txt"});
}

TEST(Outputs, DevicesAndFoldersAreNeverOutputs) {
  const std::string dir = test::temp_dir("outputs_devices");
  try {
    write_file_atomic("/dev/null", std::string("x"));
    FAIL() << "/dev/null was written";
  } catch (const Error& e) {
    EXPECT_EQ(e.code(), ErrorCode::kIo);
    EXPECT_STREQ(e.what(), "/dev/null: is a device or special file; outputs must be regular files");
  }
  EXPECT_THROW(check_output_location(dir), Error);
  EXPECT_THROW(check_output_location(dir + "/"), Error);
  EXPECT_NO_THROW(check_output_location(dir + "/new.glb"));
  EXPECT_NO_THROW(check_distinct_outputs({dir + "/a.glb", "", dir + "/b.glb", ""}));
  EXPECT_THROW(check_distinct_outputs({dir + "/a.glb", dir + "/./a.glb"}), Error);
}

}  // namespace
}  // namespace c2g2

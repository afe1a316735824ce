// A disk that fills during training: the checkpoint write fails as a clean
// error naming the checkpoint (no abort out of libtorch's writer), the
// previous checkpoint stays whole and no temporary is left behind.
#include <gtest/gtest.h>

#include <filesystem>

#include "file_state.h"
#include "run_command.h"
#include "test_paths.h"
#include "tiny_training.h"

namespace c2g2 {
namespace {

namespace fs = std::filesystem;

TEST(CheckpointFullDisk, AFailedCheckpointKeepsThePreviousOne) {
  const std::string dir = test::temp_dir("checkpoint_full_disk");
  const std::string data = test::make_tiny_dataset(dir + "/data", 24, 4);
  const std::string recipe = test::write_tiny_recipe(dir + "/vq.json", "vqvae", 8);
  const std::string train =
      std::string(C2G2_CLI_PATH) + " train vqvae --threads 1 --data " + data + " --recipe " + recipe + " --out " + dir + "/vq";
  const auto first = test::run_command(train + " --quiet --stop-after 2");
  ASSERT_EQ(first.exit_code, 0) << first.output;
  const std::string checkpoint = dir + "/vq/training/vqvae_checkpoint.pt";
  ASSERT_TRUE(fs::is_regular_file(checkpoint));
  const test::FileSnapshot previous(checkpoint);
  const test::FolderSnapshot work(dir + "/vq/training");

  // Half the checkpoint's size (dash counts ulimit -f in 512-byte blocks):
  // the next checkpoint cannot be written, the small training log can.
  const uintmax_t blocks = fs::file_size(checkpoint) / 2 / 512;
  const auto full = test::run_command("trap '' XFSZ; ulimit -f " + std::to_string(blocks) + "; exec " + train + " --quiet");
  EXPECT_EQ(full.exit_code, 1) << full.output;
  EXPECT_NE(full.output.find(checkpoint + ": write failed: File too large"), std::string::npos) << full.output;
  EXPECT_TRUE(previous.unchanged());
  EXPECT_EQ(work.added(), std::set<std::string>());
  EXPECT_FALSE(fs::exists(dir + "/vq/weights.safetensors"));

  // The kept checkpoint resumes once the disk has room again.
  const auto resumed = test::run_command(train);
  EXPECT_EQ(resumed.exit_code, 0) << resumed.output;
  EXPECT_NE(resumed.output.find("resumed from step 2"), std::string::npos) << resumed.output;
}

}  // namespace
}  // namespace c2g2

// c2g2 corpus, train and eval driven end to end on small data.
#include <gtest/gtest.h>

#include <filesystem>

#include "dataset/clip_dataset.h"
#include "io/atomic_file.h"
#include "io/model_pack_manifest.h"
#include "run_command.h"
#include "test_paths.h"
#include "tiny_training.h"

namespace c2g2 {
namespace {

namespace fs = std::filesystem;

test::CommandRun c2g2(const std::string& args) { return test::run_command(std::string(C2G2_CLI_PATH) + " " + args); }

TEST(TrainingCli, CorpusWritesADataset) {
  const std::string dir = test::temp_dir("cli_corpus");
  const auto r = c2g2("corpus --out " + dir + "/data --seed 3 --speakers 1 --takes 1 --min-sentences 2 --max-sentences 2");
  ASSERT_EQ(r.exit_code, 0) << r.output;
  EXPECT_NE(r.output.find("clips"), std::string::npos) << r.output;
  EXPECT_TRUE(fs::exists(dir + "/data/dataset.json"));
  EXPECT_TRUE(fs::exists(dir + "/data/takes"));
  const auto again = c2g2("corpus --out " + dir + "/data --speakers 1 --takes 1 --quiet");
  EXPECT_NE(again.exit_code, 0) << "a used directory is refused";
}

// --mean-from: the clips live in a model pack's space, so they can train its later stages.
TEST(TrainingCli, CorpusSubtractsAModelPacksMeanPose) {
  const std::string dir = test::temp_dir("cli_corpus_mean");
  const std::string small = " --seed 3 --speakers 1 --takes 1 --min-sentences 2 --max-sentences 2 --quiet";
  auto r = c2g2("corpus --out " + dir + "/data --mean-from " + C2G2_DEFAULT_MODEL_DIR + small);
  ASSERT_EQ(r.exit_code, 0) << r.output;
  EXPECT_EQ(read_clip_dataset_index(dir + "/data").mean_dir_vec,
            read_model_pack_manifest(C2G2_DEFAULT_MODEL_DIR).mean_dir_vec);

  r = c2g2("corpus --out " + dir + "/none --mean-from " + dir + "/nowhere" + small);
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_NE(r.output.find(dir + "/nowhere: not a model pack directory"), std::string::npos) << r.output;
  EXPECT_FALSE(fs::exists(dir + "/none/takes"));
}

// CLI11 refuses these before any file is read.
TEST(TrainingCli, EvalRefusesBadStreamOptions) {
  const std::string eval = "eval --model nowhere --fgd nowhere --data nowhere ";
  struct Case {
    std::string args, message;
  };
  for (const Case& c : {Case{"--stream-lookahead -0.5", "--stream-lookahead: Value -0.5 not in range 0"},
                        Case{"--stream-lookahead 0,2.5", "--stream-lookahead: Value 2.5 not in range 0"},
                        Case{"--stream-lookahead 0.5,soon", "--stream-lookahead: Failed parsing soon as a FLOAT"},
                        Case{"--stream-lookahead 0.5 --stream-hop 0", "--stream-hop: Value 0 not in range 1"},
                        Case{"--stream-lookahead 0.5 --stream-steps 0", "--stream-steps: Value 0 not in range 1"},
                        Case{"--stream-hop 4", "--stream-hop requires --stream-lookahead"}}) {
    const auto r = c2g2(eval + c.args);
    EXPECT_NE(r.exit_code, 0) << c.args;
    EXPECT_NE(r.output.find(c.message), std::string::npos) << c.args << "\n" << r.output;
    EXPECT_EQ(r.output.find("not a model pack"), std::string::npos) << c.args << ": refused after reading the inputs";
  }
}

// --device cuda on a libtorch without CUDA (or without a GPU) is a clear
// error before any training; other devices are refused by the option.
TEST(TrainingCli, DeviceCudaWithoutCudaIsAClearError) {
  const std::string dir = test::temp_dir("cli_train_device");
  const std::string data = test::make_tiny_dataset(dir + "/data", 8, 0);
  const std::string vq = test::write_tiny_recipe(dir + "/vq.json", "vqvae", 2);
  const std::string train = "train vqvae --data " + data + " --recipe " + vq + " --out " + dir + "/vq --threads 1 ";
  auto r = c2g2(train + "--device cuda --quiet");
  if (r.exit_code == 0) GTEST_SKIP() << "this build trains on a GPU";
  EXPECT_EQ(r.exit_code, 1) << r.output;
  EXPECT_NE(r.output.find("--device cuda: CUDA is not available"), std::string::npos) << r.output;
  EXPECT_FALSE(std::filesystem::exists(dir + "/vq/training/vqvae_checkpoint.pt"));
  r = c2g2(train + "--device tpu");
  EXPECT_NE(r.exit_code, 0);
  EXPECT_NE(r.output.find("--device: tpu not in {cpu,cuda}"), std::string::npos) << r.output;
  EXPECT_EQ(c2g2(train + "--device cpu --quiet").exit_code, 0);
}

TEST(TrainingCli, TrainsResumesEvaluatesAndGenerates) {
  const std::string dir = test::temp_dir("cli_train");
  const std::string data = test::make_tiny_dataset(dir + "/data", 24, 4, 8);
  const std::string vq = test::write_tiny_recipe(dir + "/vq.json", "vqvae", 8);
  auto r = c2g2("train vqvae --data " + data + " --recipe " + vq + " --out " + dir + "/vq --threads 1 --stop-after 4");
  ASSERT_EQ(r.exit_code, 0) << r.output;
  EXPECT_NE(r.output.find("stopped at step 4 of 8"), std::string::npos) << r.output;
  r = c2g2("train vqvae --data " + data + " --recipe " + vq + " --out " + dir + "/vq --threads 1");
  ASSERT_EQ(r.exit_code, 0) << r.output;
  EXPECT_NE(r.output.find("resumed from step 4"), std::string::npos) << r.output;
  EXPECT_TRUE(fs::exists(dir + "/vq/weights.safetensors"));

  // The synthetic corpus is ted_expressive; this pack's mean is ted_gesture's.
  r = c2g2("corpus --out " + dir + "/corpus --speakers 1 --takes 1 --quiet --mean-from " + dir + "/vq");
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_NE(r.output.find("vq/manifest.json: the mean pose has 27 values; skeleton ted_expressive needs 126"),
            std::string::npos)
      << r.output;

  r = c2g2("train ldm --data " + data + " --recipe " + vq + " --out " + dir + "/bad --from " + dir + "/vq");
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_NE(r.output.find("not ldm"), std::string::npos) << r.output;

  const std::string ldm = test::write_tiny_recipe(dir + "/ldm.json", "ldm", 4);
  ASSERT_EQ(c2g2("train ldm --quiet --data " + data + " --recipe " + ldm + " --out " + dir + "/ldm --from " + dir + "/vq")
                .exit_code,
            0);
  const std::string srd =
      test::write_tiny_recipe(dir + "/srd.json", "srd", 2, R"(, "max_bone_length_ratio": 1.3)");
  ASSERT_EQ(c2g2("train srd --quiet --data " + data + " --recipe " + srd + " --out " + dir + "/srd --from " + dir + "/ldm")
                .exit_code,
            0);
  r = c2g2("info " + dir + "/srd");
  EXPECT_NE(r.output.find("bone lengths bounded at x1.3 of the reference"), std::string::npos) << r.output;
  const std::string fgd = test::write_tiny_recipe(dir + "/fgd.json", "fgd", 6);
  ASSERT_EQ(c2g2("train fgd --quiet --data " + data + " --recipe " + fgd + " --out " + dir + "/fgd").exit_code, 0);

  r = c2g2("eval --model " + dir + "/ldm --fgd " + dir + "/fgd --data " + data + " --steps 2 --threads 1 --quiet --json " +
           dir + "/report.json");
  ASSERT_EQ(r.exit_code, 0) << r.output;
  EXPECT_NE(r.output.find("model, shuffled audio"), std::string::npos) << r.output;
  const auto report = nlohmann::json::parse(read_file(dir + "/report.json", 1 << 20));
  EXPECT_EQ(report["clips"], 8);
  r = c2g2("eval --model " + dir + "/ldm --fgd " + dir + "/fgd --data " + data +
           " --steps 2 --threads 1 --quiet --max-clips 4 --seed 3 --seeds 2 --json " + dir + "/seeds.json");
  ASSERT_EQ(r.exit_code, 0) << r.output;
  EXPECT_NE(r.output.find("mean of 2 runs, seeds 3 to 4"), std::string::npos) << r.output;
  EXPECT_EQ(nlohmann::json::parse(read_file(dir + "/seeds.json", 1 << 20))["seeds"], nlohmann::json::array({3, 4}));
  r = c2g2("eval --model " + dir + "/ldm --fgd " + dir + "/fgd --data " + data + " --seeds 0");
  EXPECT_NE(r.exit_code, 0);
  EXPECT_NE(r.output.find("--seeds"), std::string::npos) << r.output;
  r = c2g2("eval --model " + dir + "/ldm --fgd " + dir + "/fgd --data " + data +
           " --steps 2 --threads 1 --quiet --max-clips 4 --stream-lookahead 0,0.5 --stream-steps 2 --stream-hop 3 --json " +
           dir + "/streamed.json");
  ASSERT_EQ(r.exit_code, 0) << r.output;
  EXPECT_NE(r.output.find("\nmodel, streamed, look-ahead 0.5 s "), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("streamed: sampler ddim-2, hops of 3 frames"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("model, streamed, look-ahead 0 s (latency 0.200 s): FGD / model FGD "), std::string::npos)
      << r.output;
  const auto streamed = nlohmann::json::parse(read_file(dir + "/streamed.json", 1 << 20));
  EXPECT_EQ(streamed["streamed"]["hop_frames"], 3);
  EXPECT_EQ(streamed["conditions"].size(), 8u);
  // Within the option's range but not the plan's: more steps than the pack's schedule.
  r = c2g2("eval --model " + dir + "/ldm --fgd " + dir + "/fgd --data " + data +
           " --threads 1 --stream-lookahead 0.5 --stream-steps 51");
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_NE(r.output.find("eval: the stream at look-ahead 0.5 s: "), std::string::npos) << r.output;

  // The trained pack drives generate; an untrained one is refused by name.
  r = c2g2("generate --model " + dir + "/ldm --text \"One two three.\" --sampler ddim --steps 2 --threads 1 --quiet "
           "--out " + dir + "/take.json");
  ASSERT_EQ(r.exit_code, 0) << r.output;
  EXPECT_TRUE(fs::exists(dir + "/take.json"));
  r = c2g2("generate --model " + dir + "/vq --text \"One.\" --quiet --out " + dir + "/never.json");
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_NE(r.output.find("train ldm"), std::string::npos) << r.output;
  EXPECT_FALSE(fs::exists(dir + "/never.json"));
  r = c2g2("generate --model " + dir + "/ldm --quiet --out " + dir + "/never.json");
  EXPECT_NE(r.output.find("exactly one of --audio"), std::string::npos) << r.output;
}

}  // namespace
}  // namespace c2g2

// c2g2 train with several ranks on 127.0.0.1 over Gloo: two ranks with half
// the batch each train what one process does (in float64 to 1e-5 in every
// weight after 50 steps), a checkpoint resumes with
// another number of ranks, --stop-after stops every rank, a rank that dies
// stops the others with its name, and bad rendezvous settings fail clearly.
#include <gtest/gtest.h>
#include <signal.h>
#include <spawn.h>
#include <sys/wait.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <thread>

#include "io/atomic_file.h"
#include "run_command.h"
#include "test_paths.h"
#include "tiny_training.h"

namespace c2g2 {
namespace {

namespace fs = std::filesystem;

test::CommandRun c2g2(const std::string& args) { return test::run_command(std::string(C2G2_CLI_PATH) + " " + args); }

class DataParallelCli : public ::testing::Test {
 public:
  static void SetUpTestSuite() {
    dir_ = new std::string(test::temp_dir("cli_data_parallel"));
    data_ = new std::string(test::make_tiny_dataset(*dir_ + "/data", 32, 8));
  }
  static void TearDownTestSuite() {
    delete dir_;
    delete data_;
  }
  static std::string path(const std::string& name) { return *dir_ + "/" + name; }
  static std::string train(const std::string& stage, const std::string& recipe, const std::string& out,
                           const std::string& more) {
    return "train " + stage + " --data " + *data_ + " --recipe " + recipe + " --out " + out + " --threads 1 " + more;
  }
  static std::string* dir_;
  static std::string* data_;
};
std::string* DataParallelCli::dir_ = nullptr;
std::string* DataParallelCli::data_ = nullptr;

// The log's loss column, one value a row.
std::vector<double> logged_losses(const std::string& log) {
  std::ifstream in(log);
  std::string line;
  std::getline(in, line);  // header
  std::vector<double> losses;
  while (std::getline(in, line)) {
    std::stringstream row(line);
    std::string cell;
    for (int col = 0; std::getline(row, cell, ',') && col <= 3; ++col)
      if (col == 3) losses.push_back(std::stod(cell));
  }
  return losses;
}

// Trains `stage` 50 steps in one process (into NAME1) and on two ranks with
// half the batch each (NAME2), logging every step; `fields` go into the recipe.
void train_on_one_and_two(const std::string& stage, const std::string& name, const std::string& fields,
                          const std::string& more, double lr = test::kTinyLearningRate) {
  const std::string recipe = test::write_tiny_recipe(DataParallelCli::path(name + ".json"), stage, 50,
                                                     R"(, "log_every_steps": 1)" + fields, lr);
  const std::string one = DataParallelCli::path(name + "1"), two = DataParallelCli::path(name + "2");
  auto r = c2g2(DataParallelCli::train(stage, recipe, one, "--quiet " + more));
  ASSERT_EQ(r.exit_code, 0) << r.output;
  r = c2g2(DataParallelCli::train(stage, recipe, two, "--nproc-per-node 2 " + more));
  ASSERT_EQ(r.exit_code, 0) << r.output;
  EXPECT_NE(r.output.find("c2g2: 2 ranks"), std::string::npos) << r.output;
}

// In float32 the ranks' steps are one process's to float rounding: the first
// steps' losses agree within 1e-5. The gradients are summed in another order,
// though, and the training amplifies that rounding (Adam moves a weight whose
// true gradient is about 0, an attention key bias's is exactly 0, by up to
// the learning rate on the sign of its rounding noise, as its eps 1e-8 is of
// the size of float32 noise), so after 50 steps the runs agree as two runs of
// one process with other thread counts do: in their loss, not bit for bit.
void expect_two_ranks_match_one(const std::string& stage, const std::string& name, const std::string& more) {
  ASSERT_NO_FATAL_FAILURE(train_on_one_and_two(stage, name, "", more));
  const std::string one = DataParallelCli::path(name + "1"), two = DataParallelCli::path(name + "2");
  const std::string log = "/training/" + stage + "_log.csv";
  const std::vector<double> a = logged_losses(one + log), b = logged_losses(two + log);
  ASSERT_EQ(a.size(), 50u);
  ASSERT_EQ(b.size(), 50u);
  for (size_t step = 0; step < 4; ++step) EXPECT_NEAR(b[step], a[step], 1e-5 * a[step]) << stage << " step " << step + 1;
  EXPECT_NEAR(b.back(), a.back(), 0.05 * a.back()) << stage;
  EXPECT_LT(a.back(), 0.8 * a.front()) << stage << " learns";
  EXPECT_LT(b.back(), 0.8 * b.front()) << stage << " learns on two ranks";
}

TEST_F(DataParallelCli, TwoRanksWithHalfTheBatchTrainWhatOneProcessDoes) {
  expect_two_ranks_match_one("vqvae", "vq", "");
  expect_two_ranks_match_one("ldm", "ldm", "--from " + path("vq1"));
}

// max|a − b| / max|a| of the packs' tensors of the same name, the largest
// over every tensor (weights, BatchNorm statistics, codebook); its name in `worst`.
double largest_relative_difference(const std::string& pack_a, const std::string& pack_b, std::string* worst) {
  const auto a = test::weights_under(pack_a, ""), b = test::weights_under(pack_b, "");
  EXPECT_EQ(a.size(), b.size());
  double largest = 0.0;
  for (const auto& [name, values] : a) {
    const std::vector<float>& other = b.at(name);
    EXPECT_EQ(values.size(), other.size()) << name;
    double difference = 0.0, scale = 0.0;
    for (size_t i = 0; i < values.size() && i < other.size(); ++i) {
      difference = std::max(difference, std::abs(double(values[i]) - double(other[i])));
      scale = std::max(scale, std::abs(double(values[i])));
    }
    const double relative = scale > 0.0 ? difference / scale : difference;
    if (relative >= largest) {
      largest = relative;
      *worst = name;
    }
  }
  return largest;
}

// In float64 the rounding (~1e-16) is far below Adam's eps, so two ranks with
// half the batch each compute one process's run: after 50 steps every tensor
// of the written packs agrees within 1e-5 of its largest value (measured:
// 1.1e-7 and 3.2e-7; in float32 0.37 and 0.15). At a quarter of the tiny
// recipes' learning rate: at 0.002 the VQ-VAE's training amplifies any
// difference about threefold a step, float64's 2e-16 included (1e-7 in the
// loss by step 23, 0.27 in a weight by step 50), and no precision keeps that
// within 1e-5 for 50 steps.
TEST_F(DataParallelCli, InFloat64TwoRanksWithHalfTheBatchGiveOneProcesssWeights) {
  const std::string float64 = R"(, "precision": "float64")";
  constexpr double kLearningRate = test::kTinyLearningRate / 4;
  std::string worst;
  ASSERT_NO_FATAL_FAILURE(train_on_one_and_two("vqvae", "vq64_", float64, "", kLearningRate));
  EXPECT_LE(largest_relative_difference(path("vq64_1"), path("vq64_2"), &worst), 1e-5) << "vqvae: " << worst;
  ASSERT_NO_FATAL_FAILURE(train_on_one_and_two("ldm", "ldm64_", float64, "--from " + path("vq64_1"), kLearningRate));
  EXPECT_LE(largest_relative_difference(path("ldm64_1"), path("ldm64_2"), &worst), 1e-5) << "ldm: " << worst;
}

TEST_F(DataParallelCli, StopAfterStopsEveryRankAndAnotherRankCountResumes) {
  const std::string vq = test::write_tiny_recipe(path("resume.json"), "vqvae", 12);
  auto r = c2g2(train("vqvae", vq, path("straight"), "--quiet"));
  ASSERT_EQ(r.exit_code, 0) << r.output;
  r = c2g2(train("vqvae", vq, path("mixed"), "--nproc-per-node 2 --stop-after 4"));
  ASSERT_EQ(r.exit_code, 0) << r.output;
  EXPECT_NE(r.output.find("stopped at step 4 of 12"), std::string::npos) << r.output;
  EXPECT_FALSE(fs::exists(path("mixed/weights.safetensors")));
  r = c2g2(train("vqvae", vq, path("mixed"), "--stop-after 8"));  // one rank on
  ASSERT_EQ(r.exit_code, 0) << r.output;
  EXPECT_NE(r.output.find("resumed from step 4"), std::string::npos) << r.output;
  r = c2g2(train("vqvae", vq, path("mixed"), "--nproc-per-node 4"));  // four ranks to the end
  ASSERT_EQ(r.exit_code, 0) << r.output;
  EXPECT_NE(r.output.find("resumed from step 8"), std::string::npos) << r.output;
  // Resumed runs agree with the uninterrupted one on the steps' losses.
  const std::vector<double> straight = logged_losses(path("straight/training/vqvae_log.csv"));
  const std::vector<double> mixed = logged_losses(path("mixed/training/vqvae_log.csv"));
  ASSERT_EQ(mixed.size(), straight.size());
  EXPECT_NEAR(mixed.back(), straight.back(), 0.05 * straight.back());
  EXPECT_TRUE(fs::exists(path("mixed/weights.safetensors")));
}

// Rank 0 and rank 1 started by hand (as torchrun would); rank 1 is killed
// mid-run and rank 0 stops within its timeout, naming it.
TEST_F(DataParallelCli, ADeadRankStopsTheOthersNamingIt) {
  const std::string vq = test::write_tiny_recipe(path("long.json"), "vqvae", 100000);
  const int port = 29000 + static_cast<int>(::getpid() % 2000);
  pid_t pids[2];
  for (int rank = 0; rank < 2; ++rank) {
    const std::string command = "exec " + std::string(C2G2_CLI_PATH) + " " +
                                train("vqvae", vq, path("dead"), "--quiet --timeout 5 --master-addr 127.0.0.1") +
                                " --master-port " + std::to_string(port) + " --world-size 2 --rank " +
                                std::to_string(rank) + " > " + path("dead_rank" + std::to_string(rank) + ".txt") +
                                " 2>&1";
    const char* argv[] = {"/bin/sh", "-c", command.c_str(), nullptr};
    ASSERT_EQ(posix_spawn(&pids[rank], "/bin/sh", nullptr, nullptr, const_cast<char**>(argv), environ), 0);
  }
  const auto started = std::chrono::steady_clock::now();
  const std::string log = path("dead/training/vqvae_log.csv");
  while (!(fs::exists(log) && fs::file_size(log) > 200) &&
         std::chrono::steady_clock::now() - started < std::chrono::seconds(60))
    std::this_thread::sleep_for(std::chrono::milliseconds(100));
  ASSERT_TRUE(fs::exists(log)) << read_file(path("dead_rank0.txt"), 1 << 20);
  ::kill(pids[1], SIGKILL);  // the shell exec'd c2g2
  int status = 0;
  ::waitpid(pids[1], &status, 0);
  const auto killed = std::chrono::steady_clock::now();
  while (::waitpid(pids[0], &status, WNOHANG) == 0 && std::chrono::steady_clock::now() - killed < std::chrono::seconds(30))
    std::this_thread::sleep_for(std::chrono::milliseconds(100));
  const double waited = std::chrono::duration<double>(std::chrono::steady_clock::now() - killed).count();
  ASSERT_LT(waited, 30.0) << "rank 0 hangs";
  EXPECT_TRUE(WIFEXITED(status) && WEXITSTATUS(status) == 1);
  const std::string said = read_file(path("dead_rank0.txt"), 1 << 20);
  EXPECT_NE(said.find("data-parallel training: rank 0 stopped: rank 1 stopped"), std::string::npos) << said;
}

TEST_F(DataParallelCli, BadRendezvousSettingsAreClearErrors) {
  const std::string vq = test::write_tiny_recipe(path("bad.json"), "vqvae", 4);
  auto r = c2g2(train("vqvae", vq, path("bad"), "--world-size 2 --rank 1 --master-port 1 --timeout 2"));
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_NE(r.output.find("data-parallel training: rank 1 cannot reach the rendezvous at 127.0.0.1:1 within 2 s"),
            std::string::npos) << r.output;
  r = c2g2(train("vqvae", vq, path("bad"), "--world-size 2 --rank 1 --master-addr no-such-host.invalid --timeout 2"));
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_NE(r.output.find("cannot reach the rendezvous at no-such-host.invalid:29500"), std::string::npos) << r.output;
  r = c2g2(train("vqvae", vq, path("bad"), "--world-size 2 --rank 2"));
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_NE(r.output.find("rank 2 is outside a world of 2"), std::string::npos) << r.output;
  r = c2g2(train("vqvae", vq, path("bad"), "--master-port 70000"));
  EXPECT_NE(r.exit_code, 0);
  EXPECT_NE(r.output.find("--master-port: Value 70000 not in range 1 to 65535"), std::string::npos) << r.output;
  r = c2g2(train("vqvae", vq, path("bad"), "--nproc-per-node 3"));
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_NE(r.output.find("the batch_size 8 does not divide among 3 ranks"), std::string::npos) << r.output;
  r = c2g2("train vqvae --data " + *data_ + " --recipe " + vq + " --out " + path("bad") + " --threads 1");
  EXPECT_EQ(r.exit_code, 0) << r.output;
  const std::string fgd = test::write_tiny_recipe(path("fgd.json"), "fgd", 4);
  r = c2g2(train("fgd", fgd, path("bad_fgd"), "--nproc-per-node 2"));
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_NE(r.output.find("data-parallel training covers the vqvae and ldm stages; train the fgd stage in one process"),
            std::string::npos) << r.output;
}

}  // namespace
}  // namespace c2g2

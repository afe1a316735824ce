// Training: every stage runs from files to a pack that loads, an interrupted
// and resumed run ends bit-identical to an uninterrupted one, losses fall,
// the SRD quantiser stays frozen unless asked, and bad requests fail clearly.
#include <ATen/autocast_mode.h>
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>

#include "core/error.h"
#include "engine/gesture_engine.h"
#include "io/atomic_file.h"
#include "io/model_pack_manifest.h"
#include "io/safetensors.h"
#include "test_paths.h"
#include "schema_validation.h"
#include "tiny_training.h"

namespace c2g2 {
namespace {

namespace fs = std::filesystem;

bool same_file(const std::string& a, const std::string& b) { return read_file(a, 1 << 30) == read_file(b, 1 << 30); }

std::vector<std::vector<double>> log_losses(const std::string& path) {
  std::ifstream in(path);
  std::string line;
  std::getline(in, line);  // header
  std::vector<std::vector<double>> rows;
  while (std::getline(in, line)) {
    std::vector<double> row;
    std::stringstream s(line);
    std::string cell;
    for (int col = 0; std::getline(s, cell, ','); ++col)
      if (col >= 3 && col <= 4) row.push_back(std::stod(cell));  // loss and the first part
    rows.push_back(row);
  }
  return rows;
}

// The CSV column of one loss part, by its header name.
std::vector<double> log_column(const std::string& path, const std::string& name) {
  std::ifstream in(path);
  std::string line;
  std::getline(in, line);
  std::stringstream header(line);
  std::string cell;
  int index = -1;
  for (int col = 0; std::getline(header, cell, ','); ++col)
    if (cell == name) index = col;
  std::vector<double> values;
  if (index < 0) return values;
  while (std::getline(in, line)) {
    std::stringstream row(line);
    for (int col = 0; std::getline(row, cell, ','); ++col)
      if (col == index) values.push_back(std::stod(cell));
  }
  return values;
}

class Training : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    root_ = new std::string(test::temp_dir("training"));
    data_ = new std::string(test::make_tiny_dataset(*root_ + "/data", 32, 8));
  }
  static void TearDownTestSuite() {
    delete root_;
    delete data_;
  }
  static std::string* root_;
  static std::string* data_;
  std::string path(const std::string& name) const { return *root_ + "/" + name; }

  // Trains `stage` from the pack `from` twice, as the tiny recipe and with the
  // loss weight `field` at 1. The plain run logs no `column`; returns the
  // weighted run's.
  std::vector<double> optional_loss_column(TrainingStage stage, const std::string& stage_name, const std::string& from,
                                           const std::string& field, const std::string& column, int steps) const {
    const std::string plain = path(field + "_plain"), weighted = path(field + "_weighted");
    test::train_tiny(stage, *data_, test::write_tiny_recipe(plain + ".json", stage_name, steps), plain, from);
    test::train_tiny(stage, *data_,
                     test::write_tiny_recipe(weighted + ".json", stage_name, steps, R"(, ")" + field + R"(": 1.0)"),
                     weighted, from);
    EXPECT_TRUE(log_column(plain + "/training/" + stage_name + "_log.csv", column).empty());
    return log_column(weighted + "/training/" + stage_name + "_log.csv", column);
  }
};
std::string* Training::root_ = nullptr;
std::string* Training::data_ = nullptr;

TEST_F(Training, ResumedRunEqualsUninterruptedRun) {
  const std::string recipe = test::write_tiny_recipe(path("resume_vq.json"), "vqvae", 6);
  test::train_tiny(TrainingStage::kVqVae, *data_, recipe, path("vq_straight"));
  const TrainOutcome first = test::train_tiny(TrainingStage::kVqVae, *data_, recipe, path("vq_resumed"), "", 3);
  EXPECT_FALSE(first.result_written);
  EXPECT_EQ(first.run.steps_done, 3);
  EXPECT_FALSE(fs::exists(path("vq_resumed/weights.safetensors")));
  const TrainOutcome second = test::train_tiny(TrainingStage::kVqVae, *data_, recipe, path("vq_resumed"));
  EXPECT_TRUE(second.run.resumed);
  EXPECT_EQ(second.run.resumed_from_step, 3);
  EXPECT_TRUE(second.result_written);
  EXPECT_TRUE(same_file(path("vq_straight/weights.safetensors"), path("vq_resumed/weights.safetensors")));
  EXPECT_EQ(log_losses(path("vq_straight/training/vqvae_log.csv")),
            log_losses(path("vq_resumed/training/vqvae_log.csv")));
  EXPECT_EQ(log_losses(path("vq_straight/training/vqvae_log.csv")).size(), 3u);

  // The latent diffusion (audio encoder BatchNorm statistics, Adam moments)
  // resumes exactly too.
  const std::string ldm = test::write_tiny_recipe(path("resume_ldm.json"), "ldm", 4);
  test::train_tiny(TrainingStage::kLatentDiffusion, *data_, ldm, path("ldm_straight"), path("vq_straight"));
  test::train_tiny(TrainingStage::kLatentDiffusion, *data_, ldm, path("ldm_resumed"), path("vq_straight"), 1);
  test::train_tiny(TrainingStage::kLatentDiffusion, *data_, ldm, path("ldm_resumed"), path("vq_straight"));
  EXPECT_TRUE(same_file(path("ldm_straight/weights.safetensors"), path("ldm_resumed/weights.safetensors")));
}

TEST_F(Training, ParameterAverageChangesThePackNotTheRunAndResumesExactly) {
  const std::string plain = test::write_tiny_recipe(path("ema_off.json"), "vqvae", 6);
  const std::string ema = test::write_tiny_recipe(path("ema_on.json"), "vqvae", 6, R"(, "ema_decay": 0.9)");
  test::train_tiny(TrainingStage::kVqVae, *data_, plain, path("ema_off"));
  test::train_tiny(TrainingStage::kVqVae, *data_, ema, path("ema_straight"));
  // The average is written, but training itself follows the same steps.
  EXPECT_EQ(log_losses(path("ema_off/training/vqvae_log.csv")), log_losses(path("ema_straight/training/vqvae_log.csv")));
  EXPECT_FALSE(same_file(path("ema_off/weights.safetensors"), path("ema_straight/weights.safetensors")));
  test::train_tiny(TrainingStage::kVqVae, *data_, ema, path("ema_resumed"), "", 3);
  EXPECT_TRUE(test::train_tiny(TrainingStage::kVqVae, *data_, ema, path("ema_resumed")).run.resumed);
  EXPECT_TRUE(same_file(path("ema_straight/weights.safetensors"), path("ema_resumed/weights.safetensors")));
  // The latent diffusion validates with the average and its own BatchNorm
  // statistics, then puts the live model back: training does not notice.
  const std::string ldm_plain = test::write_tiny_recipe(path("ema_ldm_off.json"), "ldm", 6, R"(, "validate_every_steps": 2)");
  const std::string ldm_ema =
      test::write_tiny_recipe(path("ema_ldm_on.json"), "ldm", 6, R"(, "validate_every_steps": 2, "ema_decay": 0.9)");
  test::train_tiny(TrainingStage::kLatentDiffusion, *data_, ldm_plain, path("ema_ldm_off"), path("ema_off"));
  const TrainOutcome ldm_first =
      test::train_tiny(TrainingStage::kLatentDiffusion, *data_, ldm_ema, path("ema_ldm_on"), path("ema_off"));
  const std::string written = read_file(path("ema_ldm_on/weights.safetensors"), 1 << 30);
  // Asked again, the finished run writes the same pack and reports the same loss.
  const TrainOutcome again =
      test::train_tiny(TrainingStage::kLatentDiffusion, *data_, ldm_ema, path("ema_ldm_on"), path("ema_off"));
  EXPECT_TRUE(again.run.resumed);
  EXPECT_EQ(again.run.resumed_from_step, 6);
  EXPECT_EQ(read_file(path("ema_ldm_on/weights.safetensors"), 1 << 30), written);
  EXPECT_NEAR(again.run.final_loss, ldm_first.run.final_loss, 1e-6 * ldm_first.run.final_loss);  // from the log
  EXPECT_NEAR(again.run.validation_loss, ldm_first.run.validation_loss, 1e-9);
  EXPECT_EQ(log_losses(path("ema_ldm_off/training/ldm_log.csv")), log_losses(path("ema_ldm_on/training/ldm_log.csv")));
  EXPECT_NE(log_column(path("ema_ldm_off/training/ldm_log.csv"), "validation_loss"),
            log_column(path("ema_ldm_on/training/ldm_log.csv"), "validation_loss"));
  // A checkpoint without an average does not resume a run that keeps one.
  test::train_tiny(TrainingStage::kVqVae, *data_, plain, path("ema_mixed"), "", 3);
  EXPECT_THROW(test::train_tiny(TrainingStage::kVqVae, *data_, ema, path("ema_mixed")), Error);
}

TEST_F(Training, EveryStageLearnsAndThePackGenerates) {
  const TrainOutcome vq =
      test::train_tiny(TrainingStage::kVqVae, *data_, test::write_tiny_recipe(path("vq.json"), "vqvae", 60), path("vq"));
  const auto vq_log = log_losses(path("vq/training/vqvae_log.csv"));
  ASSERT_EQ(vq_log.size(), 30u);
  EXPECT_LT(vq_log.back()[1], 0.6 * vq_log.front()[1]) << "VQ-VAE reconstruction did not fall";
  EXPECT_GE(vq.run.validation_loss, 0.0);

  // A pack with only a VQ-VAE refuses to generate.
  const Waveform speech{std::vector<float>(36266, 0.1f)};  // one window
  GenerationOptions options;
  options.sampler = SamplerKind::kDdim;
  options.steps = 5;
  options.threads = 1;
  try {
    generate(*GestureModel::load(path("vq")), speech, options);
    FAIL() << "a pack with an untrained diffusion model generated";
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("train ldm"), std::string::npos) << e.what();
  }

  test::train_tiny(TrainingStage::kLatentDiffusion, *data_, test::write_tiny_recipe(path("ldm.json"), "ldm", 40), path("ldm"), path("vq"));
  const auto ldm_log = log_losses(path("ldm/training/ldm_log.csv"));
  EXPECT_LT(ldm_log.back()[0], ldm_log.front()[0]) << "diffusion loss did not fall";
  EXPECT_TRUE(fs::exists(path("ldm/training/vqvae_log.csv"))) << "earlier stages' logs travel with the pack";

  test::train_tiny(TrainingStage::kSpeakerDecoder, *data_, test::write_tiny_recipe(path("srd.json"), "srd", 40), path("srd"), path("ldm"));
  const auto srd_log = log_losses(path("srd/training/srd_log.csv"));
  EXPECT_LT(srd_log.back()[1], 0.8 * srd_log.front()[1]) << "SRD reconstruction did not fall";

  auto model = GestureModel::load(path("srd"));
  ASSERT_TRUE(model->has_speaker_decoder());
  EXPECT_EQ(model->manifest().diff_hidden, 32);
  EXPECT_TRUE(model->manifest().provenance["training"].contains("vqvae"));
  EXPECT_TRUE(model->manifest().provenance["training"].contains("srd"));
  for (const char* stage : {"vq", "ldm", "srd"}) {
    const std::string manifest = path(std::string(stage) + "/manifest.json");
    EXPECT_EQ(test::joined(test::schema_errors("model_pack.schema.json",
                                               nlohmann::json::parse(read_file(manifest, 1 << 20)))),
              "")
        << manifest;
  }
  options.reference_frame.assign(27, 0.0f);
  for (int b = 0; b < 9; ++b) options.reference_frame[static_cast<size_t>(3 * b + 2)] = 1.0f;
  const GenerationResult out = generate(*model, speech, options);
  EXPECT_EQ(out.unit.frames, 34);
  ASSERT_TRUE(out.real.has_value());
  for (float v : out.real->dirs) ASSERT_TRUE(std::isfinite(v));
}

TEST_F(Training, QuantiserWarmupTrainsAPlainAutoencoderFirstAndResumesExactly) {
  const std::string recipe =
      test::write_tiny_recipe(path("warm.json"), "vqvae", 8, R"(, "quantizer_warmup_steps": 4)");
  test::train_tiny(TrainingStage::kVqVae, *data_, recipe, path("warm"));
  std::ifstream in(path("warm/training/vqvae_log.csv"));
  std::string line;
  std::getline(in, line);
  std::vector<double> commitment;
  while (std::getline(in, line)) {
    std::stringstream row(line);
    std::string cell;
    for (int col = 0; std::getline(row, cell, ','); ++col)
      if (col == 5) commitment.push_back(std::stod(cell));
  }
  ASSERT_EQ(commitment.size(), 4u);  // rows at steps 2, 4, 6, 8
  EXPECT_EQ(commitment[0], 0.0);
  EXPECT_EQ(commitment[1], 0.0);
  EXPECT_GT(commitment[2], 0.0) << "quantisation starts after the warm-up";
  const auto codebook = SafetensorsFile::open(path("warm/weights.safetensors")).floats("vqvae.quantize.codebook");
  EXPECT_NE(codebook, std::vector<float>(codebook.size(), 0.0f)) << "the codebook was initialised";
  test::train_tiny(TrainingStage::kVqVae, *data_, recipe, path("warm_resumed"), "", 3);
  test::train_tiny(TrainingStage::kVqVae, *data_, recipe, path("warm_resumed"));
  EXPECT_TRUE(same_file(path("warm/weights.safetensors"), path("warm_resumed/weights.safetensors")));
}

TEST_F(Training, SrdQuantiserIsFrozenUnlessAsRun) {
  test::train_tiny(TrainingStage::kVqVae, *data_, test::write_tiny_recipe(path("q_vq.json"), "vqvae", 4), path("q_vq"));
  test::train_tiny(TrainingStage::kLatentDiffusion, *data_, test::write_tiny_recipe(path("q_ldm.json"), "ldm", 2), path("q_ldm"),
        path("q_vq"));
  test::train_tiny(TrainingStage::kSpeakerDecoder, *data_, test::write_tiny_recipe(path("q_frozen.json"), "srd", 4), path("q_frozen"),
        path("q_ldm"));
  test::train_tiny(TrainingStage::kSpeakerDecoder, *data_,
        test::write_tiny_recipe(path("q_asrun.json"), "srd", 4, R"(, "srd_quantizer": "as_run")"), path("q_asrun"),
        path("q_ldm"));
  auto codebook = [&](const std::string& pack, const std::string& key) {
    return SafetensorsFile::open(path(pack + "/weights.safetensors")).floats(key);
  };
  const auto trained = codebook("q_vq", "vqvae.quantize.codebook");
  EXPECT_EQ(codebook("q_frozen", "srd.quantize.codebook"), trained);
  EXPECT_EQ(codebook("q_frozen", "srd.encoder.conv_in.weight"), codebook("q_vq", "vqvae.encoder.conv_in.weight"));
  EXPECT_NE(codebook("q_asrun", "srd.quantize.codebook"), trained);
}

TEST_F(Training, SrdBoneLengthLossIsLoggedAndFalls) {
  test::train_tiny(TrainingStage::kVqVae, *data_, test::write_tiny_recipe(path("b_vq.json"), "vqvae", 4), path("b_vq"));
  test::train_tiny(TrainingStage::kLatentDiffusion, *data_, test::write_tiny_recipe(path("b_ldm.json"), "ldm", 2),
                   path("b_ldm"), path("b_vq"));
  const std::vector<double> bones =
      optional_loss_column(TrainingStage::kSpeakerDecoder, "srd", path("b_ldm"), "bone_length_loss_weight", "bone_length", 30);
  ASSERT_GE(bones.size(), 2u);
  EXPECT_LT(bones.back(), 0.5 * bones.front()) << "relative bone-length error did not fall";
  EXPECT_THROW(parse_training_recipe(read_file(test::write_tiny_recipe(path("b_bad.json"), "srd", 3,
                                                                       R"(, "bone_length_loss_weight": -1)"),
                                               1 << 20),
                                     "b_bad.json"),
               Error);
}

TEST_F(Training, SrdLatentNoiseTrainsADifferentDecoderThatStillLearns) {
  test::train_tiny(TrainingStage::kVqVae, *data_, test::write_tiny_recipe(path("n_vq.json"), "vqvae", 4), path("n_vq"));
  test::train_tiny(TrainingStage::kLatentDiffusion, *data_, test::write_tiny_recipe(path("n_ldm.json"), "ldm", 2),
                   path("n_ldm"), path("n_vq"));
  test::train_tiny(TrainingStage::kSpeakerDecoder, *data_, test::write_tiny_recipe(path("n_plain.json"), "srd", 30),
                   path("n_plain"), path("n_ldm"));
  test::train_tiny(TrainingStage::kSpeakerDecoder, *data_,
                   test::write_tiny_recipe(path("n_noisy.json"), "srd", 30, R"(, "latent_noise": 0.3)"),
                   path("n_noisy"), path("n_ldm"));
  EXPECT_FALSE(same_file(path("n_plain/weights.safetensors"), path("n_noisy/weights.safetensors")));
  const std::vector<double> reconstruction = log_column(path("n_noisy/training/srd_log.csv"), "reconstruction");
  ASSERT_GE(reconstruction.size(), 2u);
  EXPECT_LT(reconstruction.back(), reconstruction.front());
  EXPECT_THROW(parse_training_recipe(
                   read_file(test::write_tiny_recipe(path("n_bad.json"), "srd", 3, R"(, "latent_noise": -0.1)"), 1 << 20),
                   "n_bad.json"),
               Error);
}

TEST_F(Training, SrdRecipeBoneLengthBoundReachesThePackAndIsChecked) {
  test::train_tiny(TrainingStage::kVqVae, *data_, test::write_tiny_recipe(path("l_vq.json"), "vqvae", 4), path("l_vq"));
  test::train_tiny(TrainingStage::kSpeakerDecoder, *data_,
                   test::write_tiny_recipe(path("l_srd.json"), "srd", 2, R"(, "max_bone_length_ratio": 1.3)"),
                   path("l_srd"), path("l_vq"));
  const std::string manifest = path("l_srd/manifest.json");
  EXPECT_EQ(parse_model_pack_manifest(read_file(manifest, 1 << 20), manifest).srd_max_bone_length_ratio, 1.3);
  for (const char* bad : {R"(, "max_bone_length_ratio": 1.0)", R"(, "max_bone_length_ratio": "wide")"}) {
    try {
      parse_training_recipe(read_file(test::write_tiny_recipe(path("l_bad.json"), "srd", 3, bad), 1 << 20), "l_bad.json");
      ADD_FAILURE() << bad << " was accepted";
    } catch (const Error& e) {
      EXPECT_NE(std::string(e.what()).find("max_bone_length_ratio"), std::string::npos) << e.what();
    }
  }
}

TEST_F(Training, LdmAudioFeatureLossIsLoggedAndFalls) {
  test::train_tiny(TrainingStage::kVqVae, *data_, test::write_tiny_recipe(path("a_vq.json"), "vqvae", 4), path("a_vq"));
  const std::vector<double> features = optional_loss_column(TrainingStage::kLatentDiffusion, "ldm", path("a_vq"),
                                                            "audio_feature_loss_weight", "audio_features", 40);
  ASSERT_GE(features.size(), 2u);
  EXPECT_LT(features.back(), 0.5 * features.front()) << "audio features did not learn loudness";
}

// A tiny diffusion recipe with `extra` fields is refused, the error naming `field`.
void expect_refused(const std::string& recipe_path, const std::string& extra, const std::string& field) {
  try {
    parse_training_recipe(read_file(test::write_tiny_recipe(recipe_path, "ldm", 6, extra), 1 << 20), recipe_path);
    ADD_FAILURE() << extra << " was accepted";
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find(field), std::string::npos) << e.what();
  }
}

TEST_F(Training, LdmAudioEncoderFreezesAfterItsStepsAndResumesExactly) {
  test::train_tiny(TrainingStage::kVqVae, *data_, test::write_tiny_recipe(path("f_vq.json"), "vqvae", 4), path("f_vq"));
  // With a constant learning rate the first 4 steps of every run below are the same.
  test::train_tiny(TrainingStage::kLatentDiffusion, *data_,
                   test::write_tiny_recipe(path("f_four.json"), "ldm", 4, R"(, "audio_feature_loss_weight": 1)"),
                   path("f_four"), path("f_vq"));
  test::train_tiny(TrainingStage::kLatentDiffusion, *data_,
                   test::write_tiny_recipe(path("f_plain.json"), "ldm", 10, R"(, "audio_feature_loss_weight": 1)"),
                   path("f_plain"), path("f_vq"));
  const std::string frozen = test::write_tiny_recipe(
      path("f_frozen.json"), "ldm", 10, R"(, "audio_feature_loss_weight": 1, "audio_encoder_steps": 4, "validate_every_steps": 2)");
  test::train_tiny(TrainingStage::kLatentDiffusion, *data_, frozen, path("f_frozen"), path("f_vq"));

  // The encoder (weights and BatchNorm statistics) is where it was after its 4 steps.
  const auto encoder_after_four = test::weights_under(path("f_four"), "audio_encoder.");
  ASSERT_FALSE(encoder_after_four.empty());
  EXPECT_EQ(test::weights_under(path("f_frozen"), "audio_encoder."), encoder_after_four);
  EXPECT_NE(test::weights_under(path("f_plain"), "audio_encoder."), encoder_after_four);
  EXPECT_NE(test::weights_under(path("f_frozen"), "diffusion_net."), test::weights_under(path("f_four"), "diffusion_net."));
  // Up to the freeze the log is the plain run's, then it parts from it.
  const auto plain_log = log_losses(path("f_plain/training/ldm_log.csv"));
  const auto frozen_log = log_losses(path("f_frozen/training/ldm_log.csv"));
  ASSERT_EQ(frozen_log.size(), 5u);
  EXPECT_EQ(std::vector<std::vector<double>>(frozen_log.begin(), frozen_log.begin() + 2),
            std::vector<std::vector<double>>(plain_log.begin(), plain_log.begin() + 2));
  EXPECT_NE(frozen_log.back(), plain_log.back());
  const std::vector<double> validation = log_column(path("f_frozen/training/ldm_log.csv"), "validation_loss");
  ASSERT_EQ(validation.size(), 5u);
  for (double v : validation) EXPECT_TRUE(std::isfinite(v));

  // Interrupted before the freeze and again after it, the run ends bit-identical.
  for (int64_t stop : {3, 6}) test::train_tiny(TrainingStage::kLatentDiffusion, *data_, frozen, path("f_resumed"), path("f_vq"), stop);
  EXPECT_TRUE(test::train_tiny(TrainingStage::kLatentDiffusion, *data_, frozen, path("f_resumed"), path("f_vq")).run.resumed);
  EXPECT_TRUE(same_file(path("f_frozen/weights.safetensors"), path("f_resumed/weights.safetensors")));
  EXPECT_EQ(log_losses(path("f_frozen/training/ldm_log.csv")), log_losses(path("f_resumed/training/ldm_log.csv")));

  // A weight average would move the frozen encoder, so the recipe refuses both.
  expect_refused(path("f_bad.json"), R"(, "audio_encoder_steps": 2, "ema_decay": 0.9)", "audio_encoder_steps");
}

TEST_F(Training, LdmBfloat16NoisePredictorTracksFloat32AndResumesExactly) {
  test::train_tiny(TrainingStage::kVqVae, *data_, test::write_tiny_recipe(path("b_vq.json"), "vqvae", 4), path("b_vq"));
  test::train_tiny(TrainingStage::kLatentDiffusion, *data_, test::write_tiny_recipe(path("b_f32.json"), "ldm", 6),
                   path("b_f32"), path("b_vq"));
  const std::string bf16 =
      test::write_tiny_recipe(path("b_bf16.json"), "ldm", 6, R"(, "noise_predictor_precision": "bfloat16_autocast")");
  test::train_tiny(TrainingStage::kLatentDiffusion, *data_, bf16, path("b_bf16"), path("b_vq"));
  EXPECT_FALSE(at::autocast::is_cpu_enabled()) << "autocast left on after training";

  // The same run to bfloat16's precision: every logged loss close, none exactly the same.
  const auto f32_log = log_losses(path("b_f32/training/ldm_log.csv"));
  const auto bf16_log = log_losses(path("b_bf16/training/ldm_log.csv"));
  ASSERT_EQ(bf16_log.size(), 3u);
  ASSERT_EQ(f32_log.size(), bf16_log.size());
  for (size_t row = 0; row < f32_log.size(); ++row) {
    ASSERT_FALSE(bf16_log[row].empty());
    EXPECT_NE(bf16_log[row][0], f32_log[row][0]) << "row " << row << ": autocast changed nothing";
    EXPECT_NEAR(bf16_log[row][0], f32_log[row][0], 0.03 * f32_log[row][0]) << "row " << row;
  }
  // The pack's weights stay float32, the same tensors as the float32 run's.
  const auto f32_weights = test::weights_under(path("b_f32"), "diffusion_net.");
  const auto bf16_weights = test::weights_under(path("b_bf16"), "diffusion_net.");
  ASSERT_FALSE(bf16_weights.empty());
  ASSERT_EQ(bf16_weights.size(), f32_weights.size());
  for (const auto& [name, values] : f32_weights) EXPECT_EQ(bf16_weights.at(name).size(), values.size()) << name;

  // Resumed runs start with autocast's weight cache empty, so a stale cache in
  // the uninterrupted run would part them.
  test::train_tiny(TrainingStage::kLatentDiffusion, *data_, bf16, path("b_resumed"), path("b_vq"), 3);
  EXPECT_TRUE(test::train_tiny(TrainingStage::kLatentDiffusion, *data_, bf16, path("b_resumed"), path("b_vq")).run.resumed);
  EXPECT_TRUE(same_file(path("b_bf16/weights.safetensors"), path("b_resumed/weights.safetensors")));

  expect_refused(path("b_bad.json"), R"(, "noise_predictor_precision": "float16")", "noise_predictor_precision");
}

// Recipe precision float64 trains in double and writes a float32 pack: its
// losses are the float32 run's to float32 rounding, an interrupted run ends
// bit-identical, and a checkpoint resumes only in the precision it started in.
TEST_F(Training, Float64TracksFloat32WritesFloat32AndResumesInItsPrecision) {
  test::train_tiny(TrainingStage::kVqVae, *data_, test::write_tiny_recipe(path("d_vq.json"), "vqvae", 4), path("d_vq"));
  const std::string f32 = test::write_tiny_recipe(path("d_f32.json"), "ldm", 6);
  const std::string f64 = test::write_tiny_recipe(path("d_f64.json"), "ldm", 6, R"(, "precision": "float64")");
  test::train_tiny(TrainingStage::kLatentDiffusion, *data_, f32, path("d_f32"), path("d_vq"));
  test::train_tiny(TrainingStage::kLatentDiffusion, *data_, f64, path("d_f64"), path("d_vq"));
  const auto f32_log = log_losses(path("d_f32/training/ldm_log.csv"));
  const auto f64_log = log_losses(path("d_f64/training/ldm_log.csv"));
  ASSERT_EQ(f64_log.size(), 3u);
  ASSERT_EQ(f32_log.size(), f64_log.size());
  for (size_t row = 0; row < f32_log.size(); ++row)
    EXPECT_NEAR(f64_log[row][0], f32_log[row][0], 1e-3 * f32_log[row][0]) << "row " << row;
  EXPECT_NE(f64_log, f32_log) << "float64 changed nothing";
  // Every tensor of the pack is float32, the float32 run's names and sizes.
  const auto f32_weights = test::weights_under(path("d_f32"), "");
  const auto f64_weights = test::weights_under(path("d_f64"), "");
  for (const TensorView& t : SafetensorsFile::open(path("d_f64/weights.safetensors")).tensors())
    EXPECT_NE(t.dtype, DType::kF64) << t.name;
  ASSERT_EQ(f64_weights.size(), f32_weights.size());
  for (const auto& [name, values] : f32_weights) EXPECT_EQ(f64_weights.at(name).size(), values.size()) << name;

  test::train_tiny(TrainingStage::kLatentDiffusion, *data_, f64, path("d_resumed"), path("d_vq"), 3);
  try {
    test::train_tiny(TrainingStage::kLatentDiffusion, *data_, f32, path("d_resumed"), path("d_vq"));
    ADD_FAILURE() << "a float64 checkpoint resumed in float32";
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("ldm_checkpoint.pt: the checkpoint trained in float64, the recipe's precision is float32"),
              std::string::npos) << e.what();
  }
  EXPECT_TRUE(test::train_tiny(TrainingStage::kLatentDiffusion, *data_, f64, path("d_resumed"), path("d_vq")).run.resumed);
  EXPECT_TRUE(same_file(path("d_f64/weights.safetensors"), path("d_resumed/weights.safetensors")));

  expect_refused(path("d_bad.json"), R"(, "precision": "float16")", "precision");
  expect_refused(path("d_bad.json"), R"(, "precision": "float64", "noise_predictor_precision": "bfloat16_autocast")",
                 "precision");
}

// Population standard deviation of the values.
double standard_deviation(const std::vector<float>& v) {
  double sum = 0.0, sq = 0.0;
  for (float x : v) sum += x;
  const double mean = sum / static_cast<double>(v.size());
  for (float x : v) sq += (x - mean) * (x - mean);
  return std::sqrt(sq / static_cast<double>(v.size()));
}

// Cosine of the angle between two equally long vectors.
double cosine(const std::vector<float>& a, const std::vector<float>& b) {
  double ab = 0.0, aa = 0.0, bb = 0.0;
  for (size_t i = 0; i < a.size(); ++i) {
    ab += double(a[i]) * b[i];
    aa += double(a[i]) * a[i];
    bb += double(b[i]) * b[i];
  }
  return ab / std::sqrt(aa * bb);
}

TEST_F(Training, LdmEmbeddingInitStdScalesThePositionalEmbeddingAndNullCondition) {
  test::train_tiny(TrainingStage::kVqVae, *data_, test::write_tiny_recipe(path("e_vq.json"), "vqvae", 4), path("e_vq"));
  test::train_tiny(TrainingStage::kLatentDiffusion, *data_, test::write_tiny_recipe(path("e_one.json"), "ldm", 2),
                   path("e_one"), path("e_vq"));
  test::train_tiny(TrainingStage::kLatentDiffusion, *data_,
                   test::write_tiny_recipe(path("e_small.json"), "ldm", 2, R"(, "embedding_init_std": 0.02)"),
                   path("e_small"), path("e_vq"));
  for (const std::string name : {"diffusion_net.net.pos_embedding", "null_cond_emb"}) {
    const std::vector<float> one = test::weights_under(path("e_one"), name).at(name);
    const std::vector<float> small = test::weights_under(path("e_small"), name).at(name);
    ASSERT_EQ(one.size(), small.size()) << name;
    // Two steps move them little: the official start stays N(0, 1), the scaled one near 0.02.
    EXPECT_GT(standard_deviation(one), 0.8) << name;
    EXPECT_LT(standard_deviation(small), 0.05) << name;
    EXPECT_GT(standard_deviation(small), 0.005) << name;
    // The same draw, scaled: not a fresh one (whose cosine would be near 0).
    EXPECT_GT(cosine(one, small), 0.9) << name;
  }

  expect_refused(path("e_bad.json"), R"(, "embedding_init_std": -1)", "embedding_init_std");
}

TEST_F(Training, LdmSinusoidalPositionalEmbeddingStartsAsSinAndCosOfTheFrame) {
  test::train_tiny(TrainingStage::kVqVae, *data_, test::write_tiny_recipe(path("p_vq.json"), "vqvae", 4), path("p_vq"));
  test::train_tiny(TrainingStage::kLatentDiffusion, *data_,
                   test::write_tiny_recipe(path("p_sin.json"), "ldm", 2, R"(, "positional_embedding_init": "sinusoidal")"),
                   path("p_sin"), path("p_vq"));
  const std::string name = "diffusion_net.net.pos_embedding";
  const std::vector<float> positions = test::weights_under(path("p_sin"), name).at(name);
  const size_t width = 32;  // the tiny recipe's diff_hidden
  ASSERT_EQ(positions.size(), 34 * width);
  // Two steps at lr 0.002 move a value by well under 0.05.
  const double root2 = std::sqrt(2.0);
  for (size_t i = 0; i < width; i += 2) {
    EXPECT_NEAR(positions[i], 0.0, 0.05) << "frame 0, sin " << i;
    EXPECT_NEAR(positions[i + 1], root2, 0.05) << "frame 0, cos " << i;
  }
  EXPECT_NEAR(positions[width], root2 * std::sin(1.0), 0.05) << "frame 1, fastest sin";
  EXPECT_NEAR(positions[width + 1], root2 * std::cos(1.0), 0.05) << "frame 1, fastest cos";
  EXPECT_NEAR(positions[33 * width], root2 * std::sin(33.0), 0.05) << "frame 33, fastest sin";
  EXPECT_NEAR(positions[34 * width - 1], root2, 0.05) << "frame 33, slowest cos";
  // The null condition keeps its N(0, 1) draw.
  EXPECT_GT(standard_deviation(test::weights_under(path("p_sin"), "null_cond_emb").at("null_cond_emb")), 0.8);

  expect_refused(path("p_bad.json"), R"(, "positional_embedding_init": "learned")", "positional_embedding_init");
}

TEST_F(Training, LdmNoisePredictorDropoutReachesTheNoisePredictor) {
  test::train_tiny(TrainingStage::kVqVae, *data_, test::write_tiny_recipe(path("d_vq.json"), "vqvae", 4), path("d_vq"));
  test::train_tiny(TrainingStage::kLatentDiffusion, *data_, test::write_tiny_recipe(path("d_plain.json"), "ldm", 3),
                   path("d_plain"), path("d_vq"));
  const TrainOutcome dropped = test::train_tiny(
      TrainingStage::kLatentDiffusion, *data_,
      test::write_tiny_recipe(path("d_drop.json"), "ldm", 3, R"(, "noise_predictor_dropout": 0.3)"), path("d_drop"),
      path("d_vq"));
  EXPECT_TRUE(std::isfinite(dropped.run.final_loss));
  // The same seed and clips: only the dropout masks can part the two runs.
  EXPECT_NE(test::weights_under(path("d_drop"), "diffusion_net."), test::weights_under(path("d_plain"), "diffusion_net."));

  expect_refused(path("d_bad.json"), R"(, "noise_predictor_dropout": 0.95)", "noise_predictor_dropout");
}

TEST_F(Training, LdmSamplePredictionReachesThePackAndGenerates) {
  test::train_tiny(TrainingStage::kVqVae, *data_, test::write_tiny_recipe(path("x_vq.json"), "vqvae", 4), path("x_vq"));
  test::train_tiny(TrainingStage::kLatentDiffusion, *data_,
                   test::write_tiny_recipe(path("x_ldm.json"), "ldm", 40,
                                           R"(, "prediction": "sample", "time_input_scale": 50, "guidance_scale": 2.5)"),
                   path("x_ldm"), path("x_vq"));
  const std::string log = path("x_ldm/training/ldm_log.csv");
  EXPECT_TRUE(log_column(log, "eps_mse").empty());
  const std::vector<double> x0 = log_column(log, "x0_mse");
  ASSERT_GE(x0.size(), 2u);
  EXPECT_LT(x0.back(), x0.front()) << "x0 loss did not fall";

  auto model = GestureModel::load(path("x_ldm"));
  EXPECT_EQ(model->manifest().prediction, DiffusionPrediction::kSample);
  EXPECT_EQ(model->manifest().time_input_scale, 50.0);
  EXPECT_EQ(model->manifest().guidance_scale, 2.5);
  GenerationOptions options;
  options.sampler = SamplerKind::kDdim;
  options.steps = 5;
  options.threads = 1;
  const GenerationResult out = generate(*model, Waveform{std::vector<float>(36266, 0.1f)}, options);
  EXPECT_EQ(out.unit.frames, 34);
  for (float v : out.unit.dirs) ASSERT_TRUE(std::isfinite(v));

  for (const char* bad : {R"(, "prediction": "x1")", R"(, "guidance_scale": -1)", R"(, "guidance_scale": 101)"})
    EXPECT_THROW(parse_training_recipe(read_file(test::write_tiny_recipe(path("x_bad.json"), "ldm", 3, bad), 1 << 20),
                                       "x_bad.json"),
                 Error)
        << bad;
}

TEST_F(Training, FgdNetworkTrainsAndLoads) {
  test::train_tiny(TrainingStage::kFgd, *data_, test::write_tiny_recipe(path("fgd.json"), "fgd", 20), path("fgd"));
  const auto log = log_losses(path("fgd/training/fgd_log.csv"));
  EXPECT_LT(log.back()[0], log.front()[0]);
  const auto manifest = nlohmann::json::parse(read_file(path("fgd/manifest.json"), 1 << 20));
  EXPECT_EQ(test::joined(test::schema_errors("fgd_network.schema.json", manifest)), "");
  EXPECT_EQ(manifest["format"], "c2g2-fgd-network");
  EXPECT_EQ(manifest["feature_dim"], 8);
  EXPECT_EQ(manifest["skeleton"], "ted_gesture");
  const auto weights = SafetensorsFile::open(path("fgd/weights.safetensors"));
  EXPECT_EQ(weights.at("encoder.out_net.4.weight").shape, (std::vector<int64_t>{8, 128}));
}

TEST(TrainingRecipes, ShippedRecipesMatchTheSchemaAndParse) {
  int checked = 0;
  for (const auto& entry : fs::recursive_directory_iterator(C2G2_RECIPES_DIR)) {
    if (entry.path().extension() != ".json") continue;
    const std::string text = read_file(entry.path().string(), 1 << 20);
    EXPECT_EQ(test::joined(test::schema_errors("training_recipe.schema.json", nlohmann::json::parse(text))), "")
        << entry.path();
    EXPECT_NO_THROW(parse_training_recipe(text, entry.path().string())) << entry.path();
    ++checked;
  }
  EXPECT_GE(checked, 8);
}

TEST_F(Training, BadRequestsFailClearly) {
  auto message = [&](const std::function<void()>& f) {
    try {
      f();
    } catch (const Error& e) {
      return std::string(e.what());
    }
    return std::string("no error");
  };
  const std::string vq = test::write_tiny_recipe(path("bad_vq.json"), "vqvae", 2);
  EXPECT_NE(message([&] { test::train_tiny(TrainingStage::kLatentDiffusion, *data_, vq, path("bad1")); }).find("not ldm"),
            std::string::npos);
  const std::string ldm = test::write_tiny_recipe(path("bad_ldm.json"), "ldm", 2);
  EXPECT_NE(message([&] { test::train_tiny(TrainingStage::kLatentDiffusion, *data_, ldm, path("bad2")); }).find("--from"),
            std::string::npos);
  write_file_atomic(path("broken.json"), R"({"format": "c2g2-training-recipe", "format_version": 1,
    "name": "x", "stage": "vqvae", "optimizer": {"lr": -1}, "batch_size": 8, "steps": 2, "seed": 1})");
  EXPECT_NE(message([&] { test::train_tiny(TrainingStage::kVqVae, *data_, path("broken.json"), path("bad3")); })
                .find("optimizer.lr"),
            std::string::npos);
  write_file_atomic(path("typo.json"), R"({"format": "c2g2-training-recipe", "format_version": 1,
    "name": "x", "stage": "vqvae", "optimizer": {"lr": 0.001}, "batch_size": 8, "step": 2, "seed": 1})");
  EXPECT_NE(message([&] { test::train_tiny(TrainingStage::kVqVae, *data_, path("typo.json"), path("bad7")); })
                .find("'step' is not a recipe field"),
            std::string::npos);
  write_file_atomic(path("big_batch.json"), R"({"format": "c2g2-training-recipe", "format_version": 1,
    "name": "x", "stage": "vqvae", "optimizer": {"lr": 0.001}, "batch_size": 4096, "steps": 2, "seed": 1})");
  EXPECT_NE(message([&] { test::train_tiny(TrainingStage::kVqVae, *data_, path("big_batch.json"), path("bad4")); })
                .find("fewer than one batch"),
            std::string::npos);
  EXPECT_NE(message([&] { test::train_tiny(TrainingStage::kVqVae, path("nowhere"), vq, path("bad5")); }).find("nowhere"),
            std::string::npos);
  // A checkpoint from another stage's run is refused, not misread.
  test::train_tiny(TrainingStage::kVqVae, *data_, vq, path("bad6"), "", 1);
  fs::copy_file(path("bad6/training/vqvae_checkpoint.pt"), path("bad6/training/fgd_checkpoint.pt"));
  const std::string fgd = test::write_tiny_recipe(path("bad_fgd.json"), "fgd", 2);
  EXPECT_NE(message([&] { test::train_tiny(TrainingStage::kFgd, *data_, fgd, path("bad6")); }).find("not a checkpoint"),
            std::string::npos);
}

}  // namespace
}  // namespace c2g2

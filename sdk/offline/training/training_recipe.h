// A training recipe: which stage, the widths it creates, the optimiser, the
// length of the run and how often it checkpoints. Recipes are JSON files
// (assets_schema/training_recipe.schema.json); the official ones are in
// recipes/ at the top of the repository.
#pragma once

#include <nlohmann/json.hpp>

#include <cstdint>
#include <optional>
#include <string>

#include "io/model_pack_manifest.h"

namespace c2g2 {

enum class TrainingStage { kVqVae, kLatentDiffusion, kSpeakerDecoder, kFgd };
const char* training_stage_name(TrainingStage stage);  // "vqvae" | "ldm" | "srd" | "fgd"
std::optional<TrainingStage> find_training_stage(const std::string& name);

enum class LearningRateSchedule { kConstant, kCosine };

struct OptimizerRecipe {
  double lr = 3e-4;
  double beta1 = 0.5, beta2 = 0.9;
  double weight_decay = 0.0;
  double grad_clip_norm = 0.0;  // 0: no clipping
  LearningRateSchedule schedule = LearningRateSchedule::kConstant;
  int64_t warmup_steps = 0;
  double final_lr_fraction = 0.1;  // cosine: lr at the last step / lr
};

// Widths a stage creates; the others come from the pack it starts from.
struct RecipeWidths {
  int64_t vq_hidden = 128, latent_dim = 128, codebook_size = 1024;  // vqvae
  int64_t diff_hidden = 256, diff_depth = 4, diff_decoder_depth = 4, diff_heads = 8;  // ldm
  int64_t fgd_latent_dim = 32;  // fgd
};

// The floating-point type a stage trains in (recipe "precision").
enum class TrainingPrecision { kFloat32, kFloat64 };

enum class SrdQuantizer {
  kFrozen,  // the codebook of the VQ-VAE, untouched (what the paper describes)
  kAsRun,   // re-initialised from the first batch and EMA-updated (the official scripts)
};

struct TrainingRecipe {
  static constexpr const char* kFormat = "c2g2-training-recipe";
  static constexpr int kFormatVersion = 1;

  std::string name;
  TrainingStage stage = TrainingStage::kVqVae;
  RecipeWidths widths;
  OptimizerRecipe optimizer;
  int64_t batch_size = 128;
  int64_t epochs = 0;  // exactly one of epochs and steps is > 0
  int64_t steps = 0;
  uint64_t seed = 42;
  int64_t checkpoint_every_steps = 500;
  int64_t log_every_steps = 10;
  int64_t validate_every_steps = 0;  // 0: only at the end
  double null_cond_prob = 0.1;       // ldm
  int64_t diffusion_steps = 500;     // ldm
  SrdQuantizer srd_quantizer = SrdQuantizer::kFrozen;
  // vqvae: train this many first steps as a plain autoencoder (no
  // quantisation), then initialise the codebook from the learned latents.
  // Not in the official recipe (0); without it small runs can collapse to one
  // motion (docs/default_model.md).
  int64_t quantizer_warmup_steps = 0;
  // srd: weight of a loss on each bone's length relative to the target's.
  // Not in the official recipe (0): the plain L1 lets short bones (fingers)
  // come out far too long or short.
  double bone_length_loss_weight = 0.0;
  // srd: noise added to the frozen encoder's latents before quantisation, in
  // standard deviations of the batch's latents, so the decoder also learns
  // from the neighbouring codes a diffusion sample gives it. Not in the
  // official recipe (0).
  double latent_noise = 0.0;
  // srd: the pack's bound on its bone lengths, as a factor of the reference
  // frame's (ModelPackManifest::srd_max_bone_length_ratio; 0: none). It acts
  // when the pack generates, not in training.
  double max_bone_length_ratio = 0.0;
  // ldm: weight of a loss that makes the first two audio-encoder channels
  // follow each frame's loudness and its rise. Not in the official recipe
  // (0): trained from the ε loss alone, the raw-waveform encoder learns too
  // slowly for a short run, and the noise predictor learns to ignore it.
  double audio_feature_loss_weight = 0.0;
  // ldm: train the audio encoder for this many first steps only, then freeze
  // it (its weights and BatchNorm statistics) and compute its features of
  // every clip once, so the remaining steps train the noise predictor alone
  // at about half the cost. Not in the official recipe (0: trained to the end).
  int64_t audio_encoder_steps = 0;
  // ldm: run the noise predictor's forward pass under bfloat16 autocast (its
  // matrix products in bfloat16 on the CPU's AMX/AVX-512 units, weights,
  // optimiser and loss in float32), which cuts a step by about a third. Not in
  // the official recipe (false: float32 throughout).
  bool bfloat16_noise_predictor = false;
  // ldm: the noise predictor's positional embedding and the null condition
  // start as this times their N(0, 1) draw. They barely move in training, so
  // at 1 (the official start) every seed keeps its own random pattern.
  double embedding_init_std = 1.0;
  // ldm: the positional embedding's start: the official N(0, 1) draw, or
  // sin/cos of the frame index (as in the original Transformer, scaled to the
  // same standard deviation), the same for every seed and smooth in time.
  bool sinusoidal_positional_embedding = false;
  // ldm: dropout on the noise predictor's attention and MLP outputs in
  // training, against overfitting the few clips of a small corpus. Not in the
  // official recipe (0).
  double noise_predictor_dropout = 0.0;
  // ldm: the noise predictor's time input scale and what it predicts. Not in
  // the official recipe (1, ε): the raw β_t barely tells the network the noise
  // level, and the ε loss gives the noisy steps, where only the condition can
  // say what the motion is, almost no weight.
  double time_input_scale = 1.0;
  DiffusionPrediction prediction = DiffusionPrediction::kEpsilon;
  // ldm: the classifier-free guidance scale the pack samples with by default
  // (the official 1.15); a property of the trained network, so it is chosen
  // by evaluating it (c2g2 eval --guidance) and recorded here.
  double guidance_scale = 1.15;
  // Any stage: the pack gets an exponential moving average of the trained
  // parameters with this decay instead of their last values (0: off, as the
  // official recipes; parameter_average.h). Validation losses are the average's.
  double ema_decay = 0.0;
  // Any stage: float64 trains the stage's modules, clips and losses in
  // double precision (random draws are still made in float32 and converted,
  // so they are those of a float32 run). Its rounding is far below Adam's
  // eps, so data-parallel ranks compute one process's run instead of
  // drifting apart on float32 rounding; for proofs and debugging, at a
  // multiple of the cost. Packs are written in float32 either way. Not in the
  // official recipes (float32).
  TrainingPrecision precision = TrainingPrecision::kFloat32;

  nlohmann::json source = nlohmann::json::object();  // the recipe as read, for provenance
};

// Parses and validates; errors name `label` and the field.
TrainingRecipe parse_training_recipe(const std::string& json_text, const std::string& label);
TrainingRecipe read_training_recipe(const std::string& path);

}  // namespace c2g2

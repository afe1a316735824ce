// manifest.json of a model pack: what the weights are (skeleton, widths,
// schedule, guidance, mean pose), how to sample by default, and where they
// came from. A pack is a directory with manifest.json + weights.safetensors;
// assets_schema/model_pack.schema.json is the normative description.
#pragma once

#include <nlohmann/json.hpp>

#include <cstdint>
#include <string>
#include <vector>

namespace c2g2 {

// What the noise predictor outputs. The official models predict the noise ε;
// ours may predict the clean latent x0 ("sample") or v = √ᾱ·ε − √(1−ᾱ)·x0
// ("velocity", ε-like at low noise and x0-like at high noise).
enum class DiffusionPrediction { kEpsilon, kSample, kVelocity };
// "epsilon" | "sample" | "velocity".
const char* diffusion_prediction_name(DiffusionPrediction p);

class JsonFields;
// The optional "time_input_scale" (> 0, absent: 1) and "prediction" (absent:
// "epsilon") of `parent`, a manifest's diffusion object or an ldm recipe;
// errors name `path_prefix` + the field.
void read_diffusion_parameterisation(const JsonFields& f, const nlohmann::json& parent, const std::string& path_prefix,
                                     double* time_input_scale, DiffusionPrediction* prediction);

// The "mean_dir_vec" field of `root` (a pack's or an FGD network's
// manifest): pose_dim float32 values whose bone vectors are each at most
// kMaxDirectionLength long (core/limits.h), as a mean of unit vectors is.
std::vector<float> read_mean_dir_vec(const JsonFields& f, const nlohmann::json& root, int64_t pose_dim);

// The smallest bone-length bound a pack or recipe may ask for.
constexpr double kMinBoneLengthRatio = 1.001;

struct ModelPackManifest {
  static constexpr const char* kFormat = "c2g2-model-pack";
  static constexpr int kFormatVersion = 1;
  static constexpr uint64_t kMaxFileBytes = uint64_t(16) << 20;

  std::string name;
  std::string skeleton;  // "ted_expressive" | "ted_gesture"
  int64_t pose_dim = 126;
  int64_t n_poses = 34;
  int64_t n_pre_poses = 4;
  double fps = 15.0;
  int64_t sample_rate = 16000;
  int64_t window_samples = 36267;

  int64_t vq_hidden = 128;
  int64_t latent_dim = 128;
  int64_t codebook_size = 1024;

  int64_t diff_hidden = 256;
  int64_t diff_depth = 4;
  int64_t diff_decoder_depth = 4;
  int64_t diff_heads = 8;
  int64_t num_steps = 500;
  double beta_1 = 1e-4;
  double beta_T = 0.02;
  double guidance_scale = 1.15;
  int64_t smoothing_t0 = 25;
  double null_cond_prob = 0.1;
  // Ours, not official (1 and ε there): the network's time input is
  // s·β_t (β_t alone spans 1e-4..0.02, too narrow for the first Linear to
  // tell the noise level), and what the network predicts.
  double time_input_scale = 1.0;
  DiffusionPrediction prediction = DiffusionPrediction::kEpsilon;

  bool has_srd = false;
  int64_t srd_cond_dim = 64;
  // Ours (absent: 0, unbounded, as official): the speaker decoder's bone
  // lengths are clamped to within this factor of the reference frame's.
  double srd_max_bone_length_ratio = 0.0;

  std::vector<float> mean_dir_vec;  // pose_dim values

  std::string default_sampler = "ddpm";  // "ddpm" | "ddim"
  int64_t default_steps = 500;
  double default_ddim_eta = 0.0;
  uint64_t default_seed = 10;

  nlohmann::json provenance = nlohmann::json::object();
  std::string licence;
};

// Parses and validates; errors name `label` (the file) and the field.
ModelPackManifest parse_model_pack_manifest(const std::string& json_text, const std::string& label);
std::string model_pack_manifest_to_json(const ModelPackManifest& manifest);

struct ModelPackPaths {
  std::string manifest, weights;
};
ModelPackPaths model_pack_paths(const std::string& pack_dir);

// The manifest of the pack in `pack_dir`, without its weights (kIo when the
// directory or file is missing; parse errors name manifest.json).
ModelPackManifest read_model_pack_manifest(const std::string& pack_dir);

// Throws kModelIncompatible naming the pack when its provenance says its
// latent diffusion was never trained (a pack written after `train vqvae`).
void require_trained_diffusion(const ModelPackManifest& manifest, const std::string& label);

}  // namespace c2g2

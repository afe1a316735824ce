#include "io/model_pack_manifest.h"

#include <cmath>
#include <filesystem>
#include <limits>

#include "core/error.h"
#include "io/atomic_file.h"
#include "io/json_fields.h"
#include "motion/skeleton.h"

namespace c2g2 {
using nlohmann::json;

const char* diffusion_prediction_name(DiffusionPrediction p) {
  switch (p) {
    case DiffusionPrediction::kSample: return "sample";
    case DiffusionPrediction::kVelocity: return "velocity";
    case DiffusionPrediction::kEpsilon: break;
  }
  return "epsilon";
}

void read_diffusion_parameterisation(const JsonFields& f, const json& parent, const std::string& path_prefix,
                                     double* time_input_scale, DiffusionPrediction* prediction) {
  const std::string scale_path = path_prefix + "time_input_scale", prediction_path = path_prefix + "prediction";
  *time_input_scale = f.number_or(parent, "time_input_scale", scale_path, 0, 10000, 1.0);
  if (!(*time_input_scale > 0)) f.bad(scale_path, "must be above 0");
  const std::string name = f.string_or(parent, "prediction", prediction_path, "epsilon");
  for (DiffusionPrediction p : {DiffusionPrediction::kEpsilon, DiffusionPrediction::kSample, DiffusionPrediction::kVelocity})
    if (name == diffusion_prediction_name(p)) {
      *prediction = p;
      return;
    }
  f.bad(prediction_path, "must be \"epsilon\", \"sample\" or \"velocity\"");
}

ModelPackManifest parse_model_pack_manifest(const std::string& text, const std::string& label) {
  json root;
  try {
    root = json::parse(text);
  } catch (const nlohmann::json::exception& e) {  // not std::exception: bad_alloc is no parse error
    fail(ErrorCode::kParse, label + ": not valid JSON (" + e.what() + ")");
  }
  if (!root.is_object()) fail(ErrorCode::kParse, label + ": the manifest must be a JSON object");
  JsonFields f(label);
  if (f.string(root, "format", "format") != ModelPackManifest::kFormat)
    f.bad("format", std::string("must be \"") + ModelPackManifest::kFormat + "\"");
  const int64_t version = f.integer(root, "format_version", "format_version", 1, 1000);
  if (version != ModelPackManifest::kFormatVersion)
    f.bad("format_version", "is " + std::to_string(version) + "; this SDK reads version " +
                                std::to_string(ModelPackManifest::kFormatVersion));
  ModelPackManifest m;
  m.name = f.string(root, "name", "name");
  m.skeleton = f.string(root, "skeleton", "skeleton");
  const auto kind = find_skeleton_kind(m.skeleton);
  if (!kind) f.bad("skeleton", "is \"" + m.skeleton + "\"; known skeletons: " + known_skeleton_names());
  m.pose_dim = f.integer(root, "pose_dim", "pose_dim", 3, 3 * 1024);
  if (m.pose_dim != skeleton_spec(*kind).dir_vec_width())
    f.bad("pose_dim", "is " + std::to_string(m.pose_dim) + ", which does not match skeleton " + m.skeleton);
  m.n_poses = f.integer(root, "n_poses", "n_poses", 34, 34);
  m.n_pre_poses = f.integer(root, "n_pre_poses", "n_pre_poses", 1, 33);
  m.fps = f.number(root, "fps", "fps", 1, 240);
  const json& audio = f.object(root, "audio", "audio");
  m.sample_rate = f.integer(audio, "sample_rate", "audio.sample_rate", 16000, 16000);
  m.window_samples = f.integer(audio, "window_samples", "audio.window_samples", 1, 1 << 24);

  const json& vq = f.object(root, "vqvae", "vqvae");
  m.vq_hidden = f.integer(vq, "hidden_channels", "vqvae.hidden_channels", 1, 4096);
  m.latent_dim = f.integer(vq, "latent_dim", "vqvae.latent_dim", 1, 4096);
  m.codebook_size = f.integer(vq, "codebook_size", "vqvae.codebook_size", 1, 1 << 20);
  if (f.integer(vq, "codebook_dim", "vqvae.codebook_dim", 1, 4096) != m.latent_dim)
    f.bad("vqvae.codebook_dim", "must equal vqvae.latent_dim");

  const json& diff = f.object(root, "diffusion", "diffusion");
  m.diff_hidden = f.integer(diff, "hidden_dim", "diffusion.hidden_dim", 1, 8192);
  m.diff_depth = f.integer(diff, "depth", "diffusion.depth", 1, 64);
  m.diff_decoder_depth = f.integer(diff, "decoder_depth", "diffusion.decoder_depth", 0, 64);
  m.diff_heads = f.integer(diff, "num_heads", "diffusion.num_heads", 1, 256);
  if (m.diff_hidden % m.diff_heads != 0) f.bad("diffusion.num_heads", "must divide diffusion.hidden_dim");
  const json& sched = f.object(diff, "schedule", "diffusion.schedule");
  m.num_steps = f.integer(sched, "num_steps", "diffusion.schedule.num_steps", 1, 100000);
  m.beta_1 = f.number(sched, "beta_1", "diffusion.schedule.beta_1", 0, 1);
  m.beta_T = f.number(sched, "beta_T", "diffusion.schedule.beta_T", 0, 1);
  if (f.string(sched, "mode", "diffusion.schedule.mode") != "linear")
    f.bad("diffusion.schedule.mode", "must be \"linear\"");
  m.guidance_scale = f.number(diff, "guidance_scale", "diffusion.guidance_scale", -100, 100);
  m.smoothing_t0 = f.integer(diff, "smoothing_t0", "diffusion.smoothing_t0", 0, 100000);
  m.null_cond_prob = f.number(diff, "null_cond_prob", "diffusion.null_cond_prob", 0, 1);
  read_diffusion_parameterisation(f, diff, "diffusion.", &m.time_input_scale, &m.prediction);

  if (!root.contains("srd")) f.bad("srd", "is missing (use null for a pack without a speaker decoder)");
  if (!root["srd"].is_null()) {
    const json& srd = f.object(root, "srd", "srd");
    m.has_srd = true;
    m.srd_cond_dim = f.integer(srd, "cond_dim", "srd.cond_dim", 1, 4096);
    m.srd_max_bone_length_ratio =
        f.number_or(srd, "max_bone_length_ratio", "srd.max_bone_length_ratio", kMinBoneLengthRatio, 1000.0, 0.0);
  }

  m.mean_dir_vec = f.floats(root, "mean_dir_vec", "mean_dir_vec", m.pose_dim);

  const json& defaults = f.object(root, "sampler_defaults", "sampler_defaults");
  m.default_sampler = f.string(defaults, "sampler", "sampler_defaults.sampler");
  if (m.default_sampler != "ddpm" && m.default_sampler != "ddim")
    f.bad("sampler_defaults.sampler", "must be \"ddpm\" or \"ddim\"");
  m.default_steps = f.integer(defaults, "steps", "sampler_defaults.steps", 1, m.num_steps);
  m.default_ddim_eta = f.number(defaults, "ddim_eta", "sampler_defaults.ddim_eta", 0, 1);
  m.default_seed = static_cast<uint64_t>(
      f.integer(defaults, "seed", "sampler_defaults.seed", 0, std::numeric_limits<int64_t>::max()));

  m.provenance = f.object(root, "provenance", "provenance");
  m.licence = f.string(root, "licence", "licence");
  return m;
}

std::string model_pack_manifest_to_json(const ModelPackManifest& m) {
  nlohmann::ordered_json j;
  j["format"] = ModelPackManifest::kFormat;
  j["format_version"] = ModelPackManifest::kFormatVersion;
  j["name"] = m.name;
  j["skeleton"] = m.skeleton;
  j["pose_dim"] = m.pose_dim;
  j["n_poses"] = m.n_poses;
  j["n_pre_poses"] = m.n_pre_poses;
  j["fps"] = m.fps;
  j["audio"] = {{"sample_rate", m.sample_rate}, {"window_samples", m.window_samples}};
  j["vqvae"] = {{"hidden_channels", m.vq_hidden},
                {"latent_dim", m.latent_dim},
                {"codebook_size", m.codebook_size},
                {"codebook_dim", m.latent_dim}};
  j["diffusion"] = {{"hidden_dim", m.diff_hidden},
                    {"depth", m.diff_depth},
                    {"decoder_depth", m.diff_decoder_depth},
                    {"num_heads", m.diff_heads},
                    {"schedule", {{"num_steps", m.num_steps}, {"beta_1", m.beta_1}, {"beta_T", m.beta_T}, {"mode", "linear"}}},
                    {"guidance_scale", m.guidance_scale},
                    {"smoothing_t0", m.smoothing_t0},
                    {"null_cond_prob", m.null_cond_prob},
                    {"time_input_scale", m.time_input_scale},
                    {"prediction", diffusion_prediction_name(m.prediction)}};
  if (m.has_srd) {
    j["srd"] = {{"cond_dim", m.srd_cond_dim}};
    if (m.srd_max_bone_length_ratio > 0.0) j["srd"]["max_bone_length_ratio"] = m.srd_max_bone_length_ratio;
  } else {
    j["srd"] = nullptr;
  }
  j["mean_dir_vec"] = m.mean_dir_vec;
  j["sampler_defaults"] = {{"sampler", m.default_sampler},
                           {"steps", m.default_steps},
                           {"ddim_eta", m.default_ddim_eta},
                           {"seed", m.default_seed}};
  j["provenance"] = m.provenance;
  j["licence"] = m.licence;
  return j.dump(1) + "\n";
}

ModelPackPaths model_pack_paths(const std::string& pack_dir) {
  return {pack_dir + "/manifest.json", pack_dir + "/weights.safetensors"};
}

ModelPackManifest read_model_pack_manifest(const std::string& pack_dir) {
  constexpr uint64_t kMaxManifestBytes = 16 << 20;
  std::error_code ec;
  if (!std::filesystem::is_directory(pack_dir, ec))
    fail(ErrorCode::kIo, pack_dir + ": not a model pack directory (expected manifest.json and weights.safetensors)");
  const std::string path = model_pack_paths(pack_dir).manifest;
  return parse_model_pack_manifest(read_file(path, kMaxManifestBytes), path);
}

void require_trained_diffusion(const ModelPackManifest& manifest, const std::string& label) {
  const nlohmann::json& p = manifest.provenance;
  if (p.is_object() && p.contains("training") && p["training"].is_object() && !p["training"].contains("ldm"))
    fail(ErrorCode::kModelIncompatible,
         label + ": the pack's latent diffusion has not been trained yet; run `c2g2 train ldm --from` on it");
}

}  // namespace c2g2

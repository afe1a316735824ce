#include "training/training_recipe.h"

#include <set>

#include "core/error.h"
#include "io/atomic_file.h"
#include "io/json_document.h"
#include "io/json_fields.h"
#include "sampler/generation_options.h"

namespace c2g2 {
namespace {

using nlohmann::json;
constexpr uint64_t kMaxRecipeBytes = 1 << 20;
constexpr int64_t kMaxSteps = int64_t(1) << 32;

OptimizerRecipe parse_optimizer(const json& o, const JsonFields& f) {
  OptimizerRecipe r;
  r.lr = f.number(o, "lr", "optimizer.lr", 1e-9, 1.0);
  if (o.contains("betas")) {
    const json& b = o.at("betas");
    if (!b.is_array() || b.size() != 2) f.bad("optimizer.betas", "must be an array of two numbers");
    for (const json& beta : b)
      if (!beta.is_number() || beta.get<double>() < 0.0 || beta.get<double>() >= 1.0)
        f.bad("optimizer.betas", "must hold two numbers in [0, 1)");
    r.beta1 = b[0].get<double>();
    r.beta2 = b[1].get<double>();
  }
  r.weight_decay = f.number_or(o, "weight_decay", "optimizer.weight_decay", 0.0, 1.0, 0.0);
  r.grad_clip_norm = f.number_or(o, "grad_clip_norm", "optimizer.grad_clip_norm", 0.0, 1e6, 0.0);
  const std::string schedule = f.string_or(o, "schedule", "optimizer.schedule", "constant");
  if (schedule == "cosine") r.schedule = LearningRateSchedule::kCosine;
  else if (schedule != "constant") f.bad("optimizer.schedule", "must be \"constant\" or \"cosine\"");
  r.warmup_steps = f.integer_or(o, "warmup_steps", "optimizer.warmup_steps", 0, kMaxSteps, 0);
  r.final_lr_fraction = f.number_or(o, "final_lr_fraction", "optimizer.final_lr_fraction", 0.0, 1.0, 0.1);
  return r;
}

RecipeWidths parse_widths(const json& m, const JsonFields& f) {
  RecipeWidths w;
  w.vq_hidden = f.integer_or(m, "vq_hidden", "model.vq_hidden", 8, 1024, w.vq_hidden);
  w.latent_dim = f.integer_or(m, "latent_dim", "model.latent_dim", 8, 1024, w.latent_dim);
  w.codebook_size = f.integer_or(m, "codebook_size", "model.codebook_size", 2, 65536, w.codebook_size);
  w.diff_hidden = f.integer_or(m, "diff_hidden", "model.diff_hidden", 8, 4096, w.diff_hidden);
  w.diff_depth = f.integer_or(m, "diff_depth", "model.diff_depth", 1, 64, w.diff_depth);
  w.diff_decoder_depth = f.integer_or(m, "diff_decoder_depth", "model.diff_decoder_depth", 1, 64, w.diff_decoder_depth);
  w.diff_heads = f.integer_or(m, "diff_heads", "model.diff_heads", 1, 64, w.diff_heads);
  w.fgd_latent_dim = f.integer_or(m, "fgd_latent_dim", "model.fgd_latent_dim", 2, 1024, w.fgd_latent_dim);
  // The transformers split their width evenly over the heads (VQ-VAE: 4).
  if (w.latent_dim % 4 != 0) f.bad("model.latent_dim", "must be a multiple of 4 (four attention heads)");
  if (w.diff_hidden % w.diff_heads != 0) f.bad("model.diff_hidden", "must be a multiple of model.diff_heads");
  if (w.diff_hidden % 2 != 0) f.bad("model.diff_hidden", "must be even");
  return w;
}

}  // namespace

const char* training_stage_name(TrainingStage stage) {
  switch (stage) {
    case TrainingStage::kVqVae: return "vqvae";
    case TrainingStage::kLatentDiffusion: return "ldm";
    case TrainingStage::kSpeakerDecoder: return "srd";
    case TrainingStage::kFgd: return "fgd";
  }
  return "?";
}

std::optional<TrainingStage> find_training_stage(const std::string& name) {
  for (TrainingStage s : {TrainingStage::kVqVae, TrainingStage::kLatentDiffusion, TrainingStage::kSpeakerDecoder,
                          TrainingStage::kFgd})
    if (name == training_stage_name(s)) return s;
  return std::nullopt;
}

TrainingRecipe parse_training_recipe(const std::string& text, const std::string& label) {
  const json root = parse_json_document(text, label);
  if (!root.is_object()) fail(ErrorCode::kParse, label + ": a recipe must be a JSON object");
  JsonFields f(label);
  if (f.string(root, "format", "format") != TrainingRecipe::kFormat)
    f.bad("format", std::string("must be \"") + TrainingRecipe::kFormat + "\"");
  if (f.integer(root, "format_version", "format_version", 1, 1000) != TrainingRecipe::kFormatVersion)
    f.bad("format_version", "is not " + std::to_string(TrainingRecipe::kFormatVersion));
  static const std::set<std::string> kKnown = {
      "format", "format_version", "name", "description", "stage", "model", "optimizer", "batch_size", "epochs",
      "steps", "seed", "checkpoint_every_steps", "log_every_steps", "validate_every_steps", "null_cond_prob",
      "diffusion_steps", "srd_quantizer", "quantizer_warmup_steps", "bone_length_loss_weight",
      "audio_feature_loss_weight", "time_input_scale", "prediction", "guidance_scale", "ema_decay", "latent_noise",
      "max_bone_length_ratio", "audio_encoder_steps", "noise_predictor_precision",
      "embedding_init_std", "positional_embedding_init", "noise_predictor_dropout", "precision"};
  for (const auto& item : root.items())
    if (!kKnown.count(item.key())) f.bad(item.key(), "is not a recipe field (misspelt?)");
  TrainingRecipe r;
  r.source = root;
  r.name = f.string(root, "name", "name");
  const std::string stage = f.string(root, "stage", "stage");
  const auto kind = find_training_stage(stage);
  if (!kind) f.bad("stage", "is \"" + stage + "\"; one of vqvae, ldm, srd, fgd");
  r.stage = *kind;
  if (root.contains("model")) r.widths = parse_widths(f.object(root, "model", "model"), f);
  r.optimizer = parse_optimizer(f.object(root, "optimizer", "optimizer"), f);
  r.batch_size = f.integer(root, "batch_size", "batch_size", 1, 65536);
  r.epochs = f.integer_or(root, "epochs", "epochs", 1, 1000000, 0);
  r.steps = f.integer_or(root, "steps", "steps", 1, kMaxSteps, 0);
  if ((r.epochs > 0) == (r.steps > 0)) f.bad("epochs", "or 'steps' must be given, not both");
  r.seed = static_cast<uint64_t>(f.integer(root, "seed", "seed", 0, INT64_MAX));
  r.checkpoint_every_steps = f.integer_or(root, "checkpoint_every_steps", "checkpoint_every_steps", 1, kMaxSteps, 500);
  r.log_every_steps = f.integer_or(root, "log_every_steps", "log_every_steps", 1, kMaxSteps, 10);
  r.validate_every_steps = f.integer_or(root, "validate_every_steps", "validate_every_steps", 0, kMaxSteps, 0);
  r.null_cond_prob = f.number_or(root, "null_cond_prob", "null_cond_prob", 0.0, 1.0, 0.1);
  r.diffusion_steps = f.integer_or(root, "diffusion_steps", "diffusion_steps", 2, 10000, 500);
  r.quantizer_warmup_steps = f.integer_or(root, "quantizer_warmup_steps", "quantizer_warmup_steps", 0, kMaxSteps, 0);
  r.bone_length_loss_weight =
      f.number_or(root, "bone_length_loss_weight", "bone_length_loss_weight", 0.0, 100.0, 0.0);
  r.latent_noise = f.number_or(root, "latent_noise", "latent_noise", 0.0, 10.0, 0.0);
  r.max_bone_length_ratio =
      f.number_or(root, "max_bone_length_ratio", "max_bone_length_ratio", kMinBoneLengthRatio, 1000.0, 0.0);
  r.audio_feature_loss_weight =
      f.number_or(root, "audio_feature_loss_weight", "audio_feature_loss_weight", 0.0, 100.0, 0.0);
  r.audio_encoder_steps = f.integer_or(root, "audio_encoder_steps", "audio_encoder_steps", 1, kMaxSteps, 0);
  const std::string precision = f.string_or(root, "noise_predictor_precision", "noise_predictor_precision", "float32");
  if (precision == "bfloat16_autocast") r.bfloat16_noise_predictor = true;
  else if (precision != "float32") f.bad("noise_predictor_precision", "must be \"float32\" or \"bfloat16_autocast\"");
  const std::string training_precision = f.string_or(root, "precision", "precision", "float32");
  if (training_precision == "float64") r.precision = TrainingPrecision::kFloat64;
  else if (training_precision != "float32") f.bad("precision", "must be \"float32\" or \"float64\"");
  if (r.precision == TrainingPrecision::kFloat64 && r.bfloat16_noise_predictor)
    f.bad("precision", "\"float64\" cannot be combined with noise_predictor_precision \"bfloat16_autocast\"");
  r.embedding_init_std = f.number_or(root, "embedding_init_std", "embedding_init_std", 0.0, 10.0, 1.0);
  const std::string positions = f.string_or(root, "positional_embedding_init", "positional_embedding_init", "normal");
  if (positions == "sinusoidal") r.sinusoidal_positional_embedding = true;
  else if (positions != "normal") f.bad("positional_embedding_init", "must be \"normal\" or \"sinusoidal\"");
  r.noise_predictor_dropout =
      f.number_or(root, "noise_predictor_dropout", "noise_predictor_dropout", 0.0, 0.9, 0.0);
  read_diffusion_parameterisation(f, root, "", &r.time_input_scale, &r.prediction);
  r.guidance_scale = f.number_or(root, "guidance_scale", "guidance_scale", 0.0, kMaxGuidanceScale, 1.15);
  r.ema_decay = f.number_or(root, "ema_decay", "ema_decay", 0.0, 0.999999, 0.0);
  if (r.audio_encoder_steps > 0 && r.ema_decay > 0.0)
    f.bad("audio_encoder_steps", "cannot be combined with ema_decay (the average would move the frozen encoder)");
  const std::string q = f.string_or(root, "srd_quantizer", "srd_quantizer", "frozen");
  if (q == "as_run") r.srd_quantizer = SrdQuantizer::kAsRun;
  else if (q != "frozen") f.bad("srd_quantizer", "must be \"frozen\" or \"as_run\"");
  return r;
}

TrainingRecipe read_training_recipe(const std::string& path) {
  return parse_training_recipe(read_file(path, kMaxRecipeBytes), path);
}

}  // namespace c2g2

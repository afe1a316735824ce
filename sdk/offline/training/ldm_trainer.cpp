// Stage 2 (spec §6.4): ε-prediction (or, our options, x0 or v) on
// x0 = quant_conv(E(x)) of the frozen VQ-VAE, context = [E(seed poses),
// WavEncoder(audio)], the whole context replaced by the learned null
// embedding with probability null_cond_prob.
// With audio_feature_loss_weight the first two audio channels are also
// taught each frame's loudness and its rise. With audio_encoder_steps the
// audio encoder freezes after that many steps and its features of every clip
// are computed once. With noise_predictor_precision bfloat16_autocast the
// noise predictor's forward pass runs under bfloat16 autocast. With
// embedding_init_std its positional embedding and the null condition start
// as that multiple of their N(0, 1) draw; with positional_embedding_init
// sinusoidal the positional embedding starts as sin/cos of the frame index.
// With noise_predictor_dropout its transformer blocks drop out part of what
// they add to the residual stream in training.
#include <cmath>

#include "core/error.h"
#include "core/seed_mix.h"
#include "training/data_parallel.h"
#include "training/bfloat16_autocast.h"
#include "training/stage_factory.h"
#include "training/trained_pack.h"

namespace c2g2 {
namespace {

// Per pose frame (1067 samples around frame i's time): log energy, scaled so
// that silence is about −1 and speech about +1, and its rise from the frame
// before, B × 34 × 2.
torch::Tensor audio_frame_targets(const torch::Tensor& audio, int64_t frames) {
  const int64_t hop = (audio.size(1) + frames - 1) / frames;
  torch::Tensor padded = torch::constant_pad_nd(audio, {hop / 2, hop});
  torch::Tensor windows = padded.unfold(1, hop, hop).slice(1, 0, frames);
  torch::Tensor level = (torch::log(windows.pow(2).mean(-1) + 1e-5) + 8.0) / 4.0;
  torch::Tensor rise = torch::relu(level - torch::cat({level.slice(1, 0, 1), level.slice(1, 0, -1)}, 1));
  return torch::stack({level, 2.0 * rise}, -1);
}

// 1 × frames × width: sin and cos of the frame index at geometric
// frequencies (Vaswani et al. 2017), times √2 so that the values have the
// standard deviation of the official N(0, 1) start.
torch::Tensor sinusoidal_positions(int64_t frames, int64_t width) {
  torch::Tensor t = torch::arange(frames, torch::kFloat32).unsqueeze(1);
  torch::Tensor pair = torch::arange(0, width, 2, torch::kFloat32);
  torch::Tensor angle = t * torch::exp(pair * (-std::log(10000.0) / static_cast<double>(width)));
  torch::Tensor table = torch::stack({torch::sin(angle), torch::cos(angle)}, -1).reshape({frames, width});
  return (table * std::sqrt(2.0)).unsqueeze(0);
}

class LdmTrainer final : public StageTrainer {
 public:
  LdmTrainer(const TrainingRecipe& recipe, const model::ModelPack& from, const TrainingPlacement& placement)
      : null_prob_(recipe.null_cond_prob),
        audio_weight_(recipe.audio_feature_loss_weight),
        audio_encoder_steps_(recipe.audio_encoder_steps),
        bfloat16_(recipe.bfloat16_noise_predictor),
        dropout_(recipe.noise_predictor_dropout) {
    ModelPackManifest m = from.manifest;
    m.name = recipe.name;
    m.diff_hidden = recipe.widths.diff_hidden;
    m.diff_depth = recipe.widths.diff_depth;
    m.diff_decoder_depth = recipe.widths.diff_decoder_depth;
    m.diff_heads = recipe.widths.diff_heads;
    m.num_steps = recipe.diffusion_steps;
    m.null_cond_prob = recipe.null_cond_prob;
    m.time_input_scale = recipe.time_input_scale;
    m.prediction = recipe.prediction;
    m.guidance_scale = recipe.guidance_scale;
    m.default_steps = std::min<int64_t>(m.default_steps, m.num_steps);
    pack_ = model::ModelPack::create(m);
    {
      torch::NoGradGuard no_grad;
      torch::Tensor& positions = pack_->ldm->diffusion_net->net->pos_embedding;
      if (recipe.sinusoidal_positional_embedding)
        positions.copy_(sinusoidal_positions(positions.size(1), positions.size(2)));
      positions.mul_(recipe.embedding_init_std);
      pack_->ldm->null_cond_emb.mul_(recipe.embedding_init_std);
    }
    for (auto& m : pack_->ldm->diffusion_net->net->modules(/*include_self=*/false))
      if (auto* block = m->as<model::TransformerBlockImpl>()) block->residual_dropout = recipe.noise_predictor_dropout;
    pack_->vqvae = from.vqvae;
    pack_->srd = from.srd;
    pack_->vqvae->eval();
    for (auto& p : pack_->vqvae->parameters()) p.set_requires_grad(false);
    place_pack(*pack_, placement);
  }

  std::vector<std::string> loss_names() const override {
    static const char* const kLossName[] = {"eps_mse", "x0_mse", "v_mse"};
    std::vector<std::string> names = {kLossName[static_cast<int>(pack_->ldm->prediction)]};
    if (audio_weight_ > 0) names.push_back("audio_features");
    return names;
  }
  std::vector<torch::Tensor> trainable_parameters() override { return pack_->ldm->parameters(); }
  torch::nn::Module& checkpoint_module() override { return *pack_->ldm; }
  bool needs_audio() const override { return true; }
  void set_training(bool training) override {
    pack_->ldm->train(training);
    pack_->vqvae->eval();  // stage 1 stays frozen in evaluation mode
    if (audio_frozen_) pack_->ldm->audio_encoder->eval();
  }

  int64_t freeze_step() const override { return audio_encoder_steps_; }
  // Without gradients Adam leaves the encoder's weights alone: an undefined
  // gradient is skipped, where a zero one would still move them by momentum.
  void freeze() override {
    audio_frozen_ = true;
    pack_->ldm->audio_encoder->eval();
    for (auto& p : pack_->ldm->audio_encoder->parameters()) {
      p.set_requires_grad(false);
      p.mutable_grad() = torch::Tensor();
    }
  }

  // The frozen VQ-VAE gives each clip the same latents every epoch: encoded
  // once here, they save 56–61 ms of a step at batch 64 on 2 cores. Called
  // again after the freeze, it adds the audio features and keeps the latents.
  TrainingClips prepare_clips(const TrainingClips& clips) override {
    auto& vq = *pack_->vqvae;
    const int64_t seed_frames = pack_->dims.seed_frames;
    TrainingClips out = clips;
    if (!out.latent.defined()) {
      out.latent = encode_frozen(clips.dir_vec, [&](const torch::Tensor& x) { return vq.encode(x); });
      out.seed_latent = encode_frozen(clips.dir_vec, [&](const torch::Tensor& x) {
        return vq.encode_seed_frames(x.slice(1, 0, seed_frames), x.size(1));
      });
    }
    if (audio_frozen_ && !out.audio_features.defined())
      out.audio_features = encode_frozen(clips.audio, [&](const torch::Tensor& a) {
        return pack_->ldm->audio_encoder->forward(a);
      });
    return out;
  }

  // The audio encoder's BatchNorm layers are the stage's only statistics.
  void recompute_statistics(const TrainingClips& train) override {
    constexpr int64_t kChunk = 64;
    torch::NoGradGuard no_grad;
    auto& encoder = *pack_->ldm->audio_encoder;
    std::vector<std::pair<torch::nn::BatchNorm1dImpl*, c10::optional<double>>> norms;
    for (auto& m : encoder.modules(/*include_self=*/false))
      if (auto* bn = m->as<torch::nn::BatchNorm1dImpl>()) {
        norms.emplace_back(bn, bn->options.momentum());
        bn->options.momentum(c10::nullopt);  // a cumulative mean over every chunk
        bn->reset_running_stats();
      }
    const bool was_training = encoder.is_training();
    encoder.train();
    for (int64_t begin = 0; begin < train.size(); begin += kChunk)
      encoder.forward(train.audio.slice(0, begin, std::min(train.size(), begin + kChunk)));
    encoder.train(was_training);
    for (auto& [bn, momentum] : norms) bn->options.momentum(momentum);
  }

  bool supports_data_parallel() const override { return true; }
  // The audio encoder's BatchNorm layers see every rank's clips.
  void join_group(DataParallelGroup& group) override {
    pack_->ldm->audio_encoder->rank_sum = [&group](torch::Tensor& t) { group.sum(t); };
  }

  StageLosses batch_loss(const TrainingClips& batch, const BatchShard& shard) override {
    if (!batch.latent.defined() || !batch.seed_latent.defined())
      fail(ErrorCode::kInternal, "latent diffusion training: the clips were not prepared (prepare_clips)");
    const torch::Tensor& x0 = batch.latent;
    const int64_t b = x0.size(0);
    const torch::Tensor audio =
        batch.audio_features.defined() ? batch.audio_features : pack_->ldm->audio_encoder(batch.audio);
    torch::Tensor context = model::LatentDiffusionImpl::assemble_context(batch.seed_latent, audio);
    const int64_t steps = pack_->ldm->diffusion_net->var_sched->num_steps;
    // Drawn for the global batch, this rank's rows taken: the ranks draw what
    // one process would.
    std::vector<int64_t> shape = x0.sizes().vec();
    // Drawn on the CPU in float32 whatever the placement, then moved: every
    // placement draws the same numbers.
    torch::Tensor t = shard_draw(shard, b, [&](int64_t rows) { return torch::randint(1, steps + 1, {rows}, torch::kInt64); })
                          .to(x0.device());
    torch::Tensor eps = shard_draw(shard, b, [&](int64_t rows) {
                          shape[0] = rows;
                          return torch::randn(shape);
                        }).to(x0.options());
    torch::Tensor drop =
        (shard_draw(shard, b, [&](int64_t rows) { return torch::rand({rows}); }) < null_prob_).to(x0.device());
    // Dropout masks come from each rank's own stream after the shared draws.
    if (shard.ranks > 1 && dropout_ > 0.0)
      torch::manual_seed(mix_seed(static_cast<uint64_t>(torch::randint(1, int64_t(1) << 62, {1}).item<int64_t>()),
                                  static_cast<uint64_t>(shard.rank)));
    torch::Tensor loss;
    {
      Bfloat16Autocast autocast(bfloat16_);  // the audio encoder above stays float32
      loss = pack_->ldm->loss(x0, context, t, eps, drop);
    }
    if (audio_weight_ <= 0) return {loss, {loss.detach()}};
    torch::Tensor features =
        torch::mse_loss(audio.slice(2, 0, 2), audio_frame_targets(batch.audio, audio.size(1)));
    return {loss + audio_weight_ * features, {loss.detach(), features.detach()}};
  }

  void write_result(const std::string& out_dir, const nlohmann::json& summary) override {
    write_trained_pack(*pack_, TrainingStage::kLatentDiffusion, summary, out_dir);
  }

 private:
  double null_prob_;
  double audio_weight_;
  int64_t audio_encoder_steps_;
  bool bfloat16_;
  double dropout_;
  bool audio_frozen_ = false;
  std::shared_ptr<model::ModelPack> pack_;
};

}  // namespace

std::unique_ptr<StageTrainer> make_ldm_trainer(const TrainingRecipe& recipe, const model::ModelPack& from,
                                               const TrainingPlacement& placement) {
  return std::make_unique<LdmTrainer>(recipe, from, placement);
}

}  // namespace c2g2

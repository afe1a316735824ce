// Stage 2 (spec §6.4): ε-prediction on x0 = quant_conv(E(x)) of the frozen
// VQ-VAE, context = [E(seed poses), WavEncoder(audio)], the whole context
// replaced by the learned null embedding with probability null_cond_prob.
#include "training/stage_factory.h"
#include "training/trained_pack.h"

namespace c2g2 {
namespace {

class LdmTrainer final : public StageTrainer {
 public:
  LdmTrainer(const TrainingRecipe& recipe, const model::ModelPack& from) : null_prob_(recipe.null_cond_prob) {
    ModelPackManifest m = from.manifest;
    m.name = recipe.name;
    m.diff_hidden = recipe.widths.diff_hidden;
    m.diff_depth = recipe.widths.diff_depth;
    m.diff_decoder_depth = recipe.widths.diff_decoder_depth;
    m.diff_heads = recipe.widths.diff_heads;
    m.num_steps = recipe.diffusion_steps;
    m.null_cond_prob = recipe.null_cond_prob;
    m.default_steps = std::min<int64_t>(m.default_steps, m.num_steps);
    pack_ = model::ModelPack::create(m);
    pack_->vqvae = from.vqvae;
    pack_->srd = from.srd;
    pack_->vqvae->eval();
    for (auto& p : pack_->vqvae->parameters()) p.set_requires_grad(false);
  }

  std::vector<std::string> loss_names() const override { return {"eps_mse"}; }
  std::vector<torch::Tensor> trainable_parameters() override { return pack_->ldm->parameters(); }
  torch::nn::Module& checkpoint_module() override { return *pack_->ldm; }
  bool needs_audio() const override { return true; }
  void set_training(bool training) override {
    pack_->ldm->train(training);
    pack_->vqvae->eval();  // stage 1 stays frozen in evaluation mode
  }

  StageLosses batch_loss(const TrainingClips& batch) override {
    const auto& d = pack_->dims;
    const torch::Tensor& x = batch.dir_vec;
    const int64_t b = x.size(0);
    torch::Tensor x0, seed_latent;
    {
      torch::NoGradGuard no_grad;
      x0 = pack_->vqvae->encode(x);
      torch::Tensor seed_poses = torch::zeros_like(x);
      seed_poses.slice(1, 0, d.seed_frames).copy_(x.slice(1, 0, d.seed_frames));
      seed_latent = pack_->vqvae->encode_seed(seed_poses);
    }
    torch::Tensor context =
        model::LatentDiffusionImpl::assemble_context(seed_latent, pack_->ldm->audio_encoder(batch.audio));
    const int64_t steps = pack_->ldm->diffusion_net->var_sched->num_steps;
    torch::Tensor t = torch::randint(1, steps + 1, {b}, torch::kInt64);
    torch::Tensor eps = torch::randn_like(x0);
    torch::Tensor drop = torch::rand({b}) < null_prob_;
    torch::Tensor loss = pack_->ldm->loss(x0, context, t, eps, drop);
    return {loss, {loss.detach()}};
  }

  void write_result(const std::string& out_dir, const nlohmann::json& summary) override {
    write_trained_pack(*pack_, TrainingStage::kLatentDiffusion, summary, out_dir);
  }

 private:
  double null_prob_;
  std::shared_ptr<model::ModelPack> pack_;
};

}  // namespace

std::unique_ptr<StageTrainer> make_ldm_trainer(const TrainingRecipe& recipe, const model::ModelPack& from) {
  return std::make_unique<LdmTrainer>(recipe, from);
}

}  // namespace c2g2

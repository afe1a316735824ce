// Stage 3 (spec §4): the speaker-related decoder learns real-length vectors
// from the frozen VQ-VAE's quantised latents and the clip's frame-0
// real-length reference. Only the decoder is optimised. The quantiser keeps
// the VQ-VAE's codebook untouched unless the recipe asks for the official
// scripts' behaviour (re-initialised from the first batch, EMA-updated). A
// bone_length_loss_weight adds the mean relative error of the bone lengths;
// latent_noise jitters the latents before quantisation. A recipe's
// max_bone_length_ratio goes to the pack untouched: it bounds generation only.
#include "core/error.h"
#include "model/noise_source.h"
#include "training/quantizer_state.h"
#include "training/stage_factory.h"
#include "training/trained_pack.h"

namespace c2g2 {
namespace {

class SrdTrainer final : public StageTrainer {
 public:
  SrdTrainer(const TrainingRecipe& recipe, const model::ModelPack& from, const TrainingPlacement& placement)
      : as_run_(recipe.srd_quantizer == SrdQuantizer::kAsRun),
        bone_weight_(recipe.bone_length_loss_weight),
        latent_noise_(recipe.latent_noise) {
    ModelPackManifest m = from.manifest;
    m.name = recipe.name;
    m.has_srd = true;
    m.srd_max_bone_length_ratio = recipe.max_bone_length_ratio;
    pack_ = model::ModelPack::create(m);
    pack_->vqvae = from.vqvae;
    pack_->ldm = from.ldm;
    // Everything but the decoder starts as the trained VQ-VAE.
    torch::NoGradGuard no_grad;
    auto source = from.vqvae->named_parameters(true);
    auto source_buffers = from.vqvae->named_buffers(true);
    for (auto& p : pack_->srd->named_parameters(true))
      if (p.key().rfind("decoder.", 0) != 0) p.value().copy_(source[p.key()]);
    for (auto& b : pack_->srd->named_buffers(true))
      if (b.key().rfind("decoder.", 0) != 0) b.value().copy_(source_buffers[b.key()]);
    for (auto& p : pack_->srd->parameters()) p.set_requires_grad(false);
    for (auto& p : pack_->srd->decoder->parameters()) p.set_requires_grad(true);
    place_pack(*pack_, placement);
  }

  std::vector<std::string> loss_names() const override {
    std::vector<std::string> names = {"reconstruction", "commitment"};
    if (bone_weight_ > 0) names.push_back("bone_length");
    return names;
  }
  std::vector<torch::Tensor> trainable_parameters() override { return pack_->srd->decoder->parameters(); }
  torch::nn::Module& checkpoint_module() override { return *pack_->srd; }
  void save_extra(torch::serialize::OutputArchive& a) override { save_quantizer_state(a, *pack_->srd->quantize); }
  void load_extra(torch::serialize::InputArchive& a) override { load_quantizer_state(a, *pack_->srd->quantize); }
  // The frozen encoder gives each clip the same latent every epoch.
  TrainingClips prepare_clips(const TrainingClips& clips) override {
    auto& srd = *pack_->srd;
    TrainingClips out = clips;
    out.latent = encode_frozen(clips.dir_vec, [&](const torch::Tensor& x) { return srd.encode(x); });
    return out;
  }
  void set_training(bool training) override {
    pack_->srd->train(training);
    if (!as_run_) pack_->srd->quantize->eval();
  }

  StageLosses batch_loss(const TrainingClips& batch, const BatchShard& /*shard*/) override {
    model::GlobalGeneratorNoise noise;
    torch::Tensor reference = batch.real.select(1, 0);
    // Validation scores clean codes: the augmentation is for training only.
    const double latent_noise = pack_->srd->is_training() ? latent_noise_ : 0.0;
    if (!batch.latent.defined())
      fail(ErrorCode::kInternal, "speaker decoder training: the clips were not prepared (prepare_clips)");
    model::VqVaeLoss l = pack_->srd->loss(batch.latent, batch.real, reference, &noise, latent_noise);
    torch::Tensor total = l.total;
    std::vector<torch::Tensor> parts = {l.reconstruction.detach(), l.commitment.detach()};
    if (bone_weight_ > 0) {
      const auto lengths = [](const torch::Tensor& v) { return v.view({v.size(0), v.size(1), -1, 3}).norm(2, -1); };
      const torch::Tensor target = lengths(batch.real).clamp_min(1e-6);
      torch::Tensor error = ((lengths(l.decoded) - target).abs() / target).mean();
      total = total + bone_weight_ * error;
      parts.push_back(error.detach());
    }
    return {total, parts};
  }

  void write_result(const std::string& out_dir, const nlohmann::json& summary) override {
    write_trained_pack(*pack_, TrainingStage::kSpeakerDecoder, summary, out_dir);
  }

 private:
  bool as_run_;
  double bone_weight_;
  double latent_noise_;
  std::shared_ptr<model::ModelPack> pack_;
};

}  // namespace

std::unique_ptr<StageTrainer> make_srd_trainer(const TrainingRecipe& recipe, const model::ModelPack& from,
                                               const TrainingPlacement& placement) {
  return std::make_unique<SrdTrainer>(recipe, from, placement);
}

}  // namespace c2g2

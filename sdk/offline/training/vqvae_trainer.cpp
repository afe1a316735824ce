// Stage 1 (spec §3.6): L1 reconstruction + commitment; encoder, decoder and
// the two frame convolutions optimised, the codebook learned by EMA + reset.
// With quantizer_warmup_steps the first steps skip quantisation, so the
// codebook starts from latents that already tell poses apart.
#include "model/noise_source.h"
#include "training/data_parallel.h"
#include "training/quantizer_state.h"
#include "training/stage_factory.h"
#include "training/trained_pack.h"

namespace c2g2 {
namespace {

class VqVaeTrainer final : public StageTrainer {
 public:
  VqVaeTrainer(const TrainingRecipe& recipe, const ClipDatasetIndex& dataset, const nlohmann::json& provenance,
               const TrainingPlacement& placement)
      : warmup_steps_(recipe.quantizer_warmup_steps) {
    ModelPackManifest m;
    m.name = recipe.name;
    m.skeleton = dataset.spec().name;
    m.pose_dim = dataset.spec().dir_vec_width();
    m.vq_hidden = recipe.widths.vq_hidden;
    m.latent_dim = recipe.widths.latent_dim;
    m.codebook_size = recipe.widths.codebook_size;
    m.mean_dir_vec = dataset.mean_dir_vec;
    m.provenance = {{"source", "trained with c2g2 train"}, {"dataset", provenance}};
    m.licence = "as the training data";
    pack_ = model::ModelPack::create(m);
    place_pack(*pack_, placement);
  }

  std::vector<std::string> loss_names() const override { return {"reconstruction", "commitment"}; }
  std::vector<torch::Tensor> trainable_parameters() override {
    std::vector<torch::Tensor> p;
    auto& vq = *pack_->vqvae;
    for (torch::nn::Module* m : std::initializer_list<torch::nn::Module*>{
             vq.encoder.get(), vq.decoder.get(), vq.quant_conv.get(), vq.post_quant_conv.get()})
      for (auto& t : m->parameters()) p.push_back(t);
    return p;
  }
  torch::nn::Module& checkpoint_module() override { return *pack_->vqvae; }
  void save_extra(torch::serialize::OutputArchive& a) override { save_quantizer_state(a, *pack_->vqvae->quantize); }
  void load_extra(torch::serialize::InputArchive& a) override { load_quantizer_state(a, *pack_->vqvae->quantize); }
  void set_training(bool training) override { pack_->vqvae->train(training); }

  void begin_step(int64_t step) override { step_ = step; }

  // Every rank's quantiser updates its codebook from the latents of the whole
  // global batch, so the codebooks stay the same and match one process's.
  bool supports_data_parallel() const override { return true; }
  void join_group(DataParallelGroup& group) override {
    pack_->vqvae->quantize->gather_rows = [&group](const torch::Tensor& rows) { return group.gather_rows(rows); };
  }

  StageLosses batch_loss(const TrainingClips& batch, const BatchShard& /*shard*/) override {
    auto& vq = *pack_->vqvae;
    if (step_ < warmup_steps_) {
      torch::Tensor r = (vq.decode(vq.encode(batch.dir_vec)) - batch.dir_vec).abs().mean();
      return {r, {r.detach(), torch::zeros({})}};
    }
    model::GlobalGeneratorNoise noise;
    model::VqVaeLoss l = pack_->vqvae->loss(batch.dir_vec, &noise);
    return {l.total, {l.reconstruction.detach(), l.commitment.detach()}};
  }

  void write_result(const std::string& out_dir, const nlohmann::json& summary) override {
    write_trained_pack(*pack_, TrainingStage::kVqVae, summary, out_dir);
  }

 private:
  int64_t warmup_steps_;
  int64_t step_ = 0;  // of the training step under way (validation reuses the last one)
  std::shared_ptr<model::ModelPack> pack_;
};

}  // namespace

std::unique_ptr<StageTrainer> make_vqvae_trainer(const TrainingRecipe& recipe, const ClipDatasetIndex& dataset,
                                                 const nlohmann::json& provenance,
                                                 const TrainingPlacement& placement) {
  return std::make_unique<VqVaeTrainer>(recipe, dataset, provenance, placement);
}

}  // namespace c2g2

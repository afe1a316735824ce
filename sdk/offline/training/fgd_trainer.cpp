// The FGD feature network (spec §9.2) trained as an autoencoder of the
// dataset's clips in model space: mean |x − Dec(Enc(x))|.
#include "model/fgd_network.h"
#include "training/stage_factory.h"
#include "training/training_placement.h"

namespace c2g2 {
namespace {

class FgdTrainer final : public StageTrainer {
 public:
  FgdTrainer(const TrainingRecipe& recipe, const ClipDatasetIndex& dataset, const nlohmann::json& provenance,
             const TrainingPlacement& placement)
      : autoencoder_(dataset.spec().dir_vec_width(), 34, recipe.widths.fgd_latent_dim) {
    place_module(*autoencoder_, placement);
    manifest_.name = recipe.name;
    manifest_.skeleton = dataset.spec().name;
    manifest_.pose_dim = dataset.spec().dir_vec_width();
    manifest_.frames = 34;
    manifest_.feature_dim = recipe.widths.fgd_latent_dim;
    manifest_.mean_dir_vec = dataset.mean_dir_vec;
    manifest_.provenance["dataset"] = provenance;
  }

  std::vector<std::string> loss_names() const override { return {"reconstruction"}; }
  std::vector<torch::Tensor> trainable_parameters() override { return autoencoder_->parameters(); }
  torch::nn::Module& checkpoint_module() override { return *autoencoder_; }
  void set_training(bool training) override { autoencoder_->train(training); }

  StageLosses batch_loss(const TrainingClips& batch, const BatchShard& /*shard*/) override {
    torch::Tensor loss = (autoencoder_->reconstruct(batch.dir_vec) - batch.dir_vec).abs().mean();
    return {loss, {loss.detach()}};
  }

  void write_result(const std::string& out_dir, const nlohmann::json& summary) override {
    manifest_.provenance["training"] = summary;
    autoencoder_->eval();
    place_module(*autoencoder_, TrainingPlacement{});  // written in float32 from the CPU, as packs
    model::save_fgd_network(manifest_, *autoencoder_, out_dir);
  }

 private:
  model::FgdNetworkManifest manifest_;
  model::FgdAutoencoder autoencoder_;
};

}  // namespace

std::unique_ptr<StageTrainer> make_fgd_trainer(const TrainingRecipe& recipe, const ClipDatasetIndex& dataset,
                                               const nlohmann::json& provenance,
                                               const TrainingPlacement& placement) {
  return std::make_unique<FgdTrainer>(recipe, dataset, provenance, placement);
}

}  // namespace c2g2

// Creates the trainer of each stage. VQ-VAE and FGD start from the dataset
// alone; the latent diffusion and the speaker decoder start from a pack that
// holds a trained VQ-VAE. Each trains on `placement` (made after its initial
// weights are drawn, so those are a float32 CPU run's).
#pragma once

#include <memory>
#include <string>

#include "dataset/clip_dataset.h"
#include "model/model_pack.h"
#include "training/stage_trainer.h"
#include "training/training_placement.h"
#include "training/training_recipe.h"

namespace c2g2 {

std::unique_ptr<StageTrainer> make_vqvae_trainer(const TrainingRecipe& recipe, const ClipDatasetIndex& dataset,
                                                 const nlohmann::json& dataset_provenance,
                                                 const TrainingPlacement& placement);
std::unique_ptr<StageTrainer> make_ldm_trainer(const TrainingRecipe& recipe, const model::ModelPack& from,
                                               const TrainingPlacement& placement);
std::unique_ptr<StageTrainer> make_srd_trainer(const TrainingRecipe& recipe, const model::ModelPack& from,
                                               const TrainingPlacement& placement);
std::unique_ptr<StageTrainer> make_fgd_trainer(const TrainingRecipe& recipe, const ClipDatasetIndex& dataset,
                                               const nlohmann::json& dataset_provenance,
                                               const TrainingPlacement& placement);

}  // namespace c2g2

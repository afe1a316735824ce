// Writing a stage's result as a model pack. The manifest's provenance keeps
// a summary of every stage trained so far under "training", which is how a
// pack whose diffusion model has not been trained yet is recognised.
#pragma once

#include <nlohmann/json.hpp>

#include <string>
#include <vector>

#include "model/model_pack.h"
#include "training/training_placement.h"
#include "training/training_recipe.h"

namespace c2g2 {

// Puts the modules the pack holds (VQ-VAE, latent diffusion, speaker
// decoder) on `placement`'s device and type, as the stage trains them.
void place_pack(model::ModelPack& pack, const TrainingPlacement& placement);

// Writes the pack in float32 from the CPU, whatever it trained in (it is
// moved there: the last thing a stage does).
void write_trained_pack(model::ModelPack& pack, TrainingStage stage, const nlohmann::json& summary,
                        const std::string& out_dir);

// Throws kInvalidArgument naming `what` unless the two mean poses (bones × 3)
// agree to 1e-5: models, FGD networks and datasets with different means work
// in different model spaces.
void require_same_mean_pose(const std::vector<float>& a, const std::vector<float>& b, const std::string& what);

}  // namespace c2g2

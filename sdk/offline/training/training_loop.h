// The training loop shared by every stage: seeded epochs, Adam with the
// recipe's betas, learning-rate schedule and gradient clipping, a CSV loss
// log, validation, checkpoints, and resuming from a checkpoint with the same
// result as an uninterrupted run.
#pragma once

#include <string>

#include "training/stage_trainer.h"
#include "training/training_clips.h"
#include "training/training_recipe.h"
#include "training/training_run.h"

namespace c2g2 {

// File names inside work_dir, prefixed by the stage ("vqvae_log.csv", ...).
std::string training_log_path(const std::string& work_dir, TrainingStage stage);
std::string training_checkpoint_path(const std::string& work_dir, TrainingStage stage);

// Throws kInvalidArgument "<label>: the training split has N clips, fewer
// than one batch of B": checked before anything is written.
void require_one_batch(const TrainingClips& train_clips, const TrainingRecipe& recipe, const std::string& label);

TrainingRunReport run_training(StageTrainer& stage, const TrainingRecipe& recipe, const TrainingClips& train,
                               const TrainingClips* validation, const TrainingRunOptions& options);

// The recipe's learning rate at `step` (0-based) of `total` steps.
double scheduled_learning_rate(const OptimizerRecipe& optimizer, int64_t step, int64_t total);

}  // namespace c2g2

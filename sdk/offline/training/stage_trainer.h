// What the training loop needs from one stage: the tensors to optimise, the
// loss of a batch, the state a checkpoint must hold, and how to write the
// result. One implementation per stage (vqvae/ldm/srd/fgd_trainer.cpp).
#pragma once

#include <torch/torch.h>

#include <functional>
#include <string>
#include <vector>

#include "training/training_clips.h"

namespace c2g2 {

class DataParallelGroup;

// Where this rank's rows sit in the step's global batch (data-parallel
// training): each rank takes its rows of a draw made for the whole batch, so
// that the ranks together draw what one process would.
struct BatchShard {
  int64_t offset = 0;
  int64_t global_rows = 0;  // 0: the batch is the whole of the step's batch
  int rank = 0, ranks = 1;
};

// `draw(rows)` made for the global batch, this rank's `local_rows` rows of it.
inline torch::Tensor shard_draw(const BatchShard& shard, int64_t local_rows,
                                const std::function<torch::Tensor(int64_t rows)>& draw) {
  if (shard.global_rows <= 0) return draw(local_rows);
  return draw(shard.global_rows).slice(0, shard.offset, shard.offset + local_rows);
}

struct StageLosses {
  torch::Tensor total;                // what is back-propagated
  std::vector<torch::Tensor> parts;   // scalars, in the order of loss_names()
};

class StageTrainer {
 public:
  virtual ~StageTrainer() = default;

  // Names of StageLosses::parts, the CSV log's loss columns after "loss".
  virtual std::vector<std::string> loss_names() const = 0;
  virtual std::vector<torch::Tensor> trainable_parameters() = 0;
  // Every module whose parameters or buffers the checkpoint must keep.
  virtual torch::nn::Module& checkpoint_module() = 0;
  // State outside the module's parameters and buffers (quantiser EMA).
  virtual void save_extra(torch::serialize::OutputArchive&) {}
  virtual void load_extra(torch::serialize::InputArchive&) {}

  // Puts the stage's modules in training (true) or evaluation mode.
  virtual void set_training(bool training) = 0;
  // Whether the batch needs its audio (only the latent diffusion does).
  virtual bool needs_audio() const { return false; }
  // The clips with what the stage derives from them once per run rather than
  // every step (the latent diffusion: its frozen VQ-VAE's latents).
  virtual TrainingClips prepare_clips(const TrainingClips& clips) { return clips; }
  // The step from which part of the stage stays fixed (0: none). At its start,
  // or on resuming past it, the loop calls freeze() and then prepare_clips on
  // the clips it prepared before, which adds once what the frozen part
  // computes and keeps what they already have.
  virtual int64_t freeze_step() const { return 0; }
  virtual void freeze() {}
  // After a parameter average (recipe ema_decay) is swapped in: recomputes the
  // normalisation statistics for the weights now live, as a plain mean over
  // `train` (SWA's update_bn), since running statistics gathered by other
  // weights do not fit them. Stages without BatchNorm leave it empty.
  virtual void recompute_statistics(const TrainingClips& /*train*/) {}
  // Called before each training step's batch_loss with the step's index (0-based).
  virtual void begin_step(int64_t /*step*/) {}
  // The loss of one batch; random draws come from torch's global generator,
  // which the loop seeds per step. In data-parallel training `batch` is this
  // rank's part of the step's batch, as `shard` says; validation passes a
  // default shard.
  virtual StageLosses batch_loss(const TrainingClips& batch, const BatchShard& shard) = 0;

  // Data-parallel training: whether the stage trains on several ranks with
  // the result of one process, and its hook into the group (the quantiser's
  // gathers, BatchNorm over every rank's rows), called before the first step.
  virtual bool supports_data_parallel() const { return false; }
  virtual void join_group(DataParallelGroup& /*group*/) {}

  // Writes the trained result (a model pack, or the FGD network) into `out_dir`.
  virtual void write_result(const std::string& out_dir, const nlohmann::json& training_summary) = 0;
};

}  // namespace c2g2

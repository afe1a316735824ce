// One split of a clip dataset as tensors, and the seeded order in which an
// epoch visits it.
#pragma once

#include <torch/torch.h>

#include <cstdint>
#include <functional>
#include <string>
#include <vector>

#include "dataset/clip_dataset.h"
#include "training/training_placement.h"

namespace c2g2 {

struct TrainingClips {
  torch::Tensor dir_vec;  // N × 34 × D, unit vectors minus the dataset mean (model space)
  torch::Tensor real;     // N × 34 × D, real-length vectors
  torch::Tensor audio;    // N × 36 267 at 16 kHz; undefined when not loaded
  torch::Tensor speaker;  // N, int64
  // Derived once per run, not read from disk: the frozen VQ-VAE's latents of
  // dir_vec (latent diffusion, speaker decoder) and of its seed frames
  // (latent diffusion), N × 34 × d each, attached by the stage
  // (StageTrainer::prepare_clips); undefined otherwise.
  torch::Tensor latent, seed_latent;
  // The frozen audio encoder's features of audio, N × 34 × c (latent
  // diffusion with recipe audio_encoder_steps, once it has frozen).
  torch::Tensor audio_features;

  int64_t size() const { return dir_vec.defined() ? dir_vec.size(0) : 0; }
  TrainingClips select(const torch::Tensor& rows) const;  // rows: int64 indices
  TrainingClips slice(int64_t begin, int64_t end) const;
  // The clips in `placement`'s floating-point type (speaker stays int64) on its device.
  TrainingClips placed(const TrainingPlacement& placement) const;
};

// Every clip of `split` in shard order. Audio is the largest part by far and
// is read only when asked for.
TrainingClips load_training_clips(const std::string& dataset_dir, const ClipDatasetIndex& index,
                                  const std::string& split, bool with_audio);

// `encode` applied without gradients to the clips `x` (N × …) in chunks of
// 256, concatenated: how the stages that train on a frozen VQ-VAE encode
// every clip once per run instead of in every step.
torch::Tensor encode_frozen(const torch::Tensor& x, const std::function<torch::Tensor(const torch::Tensor&)>& encode);

// A permutation of 0..n−1 that depends only on (seed, epoch), so a resumed
// run visits the clips in the same order as an uninterrupted one.
std::vector<int64_t> epoch_order(int64_t n, uint64_t seed, int64_t epoch);

}  // namespace c2g2

// Stage 2 container (the code's PoseLatentDiffusion minus its VQ-VAE copies):
// audio encoder, learned null condition and the noise predictor with its
// schedule, under the official state-dict names.
#pragma once

#include <torch/torch.h>

#include "io/model_pack_manifest.h"
#include "model/audio_encoder.h"
#include "model/model_dims.h"
#include "model/noise_predictor.h"
#include "model/variance_schedule.h"

namespace c2g2::model {

struct DiffusionNetImpl : torch::nn::Module {
  DiffusionNetImpl(const ModelDims& dims, int64_t num_steps);
  NoisePredictor net{nullptr};
  VarianceSchedule var_sched{nullptr};
};
TORCH_MODULE(DiffusionNet);

struct LatentDiffusionImpl : torch::nn::Module {
  explicit LatentDiffusionImpl(const ModelDims& dims, int64_t num_steps = 500);

  // [E(seed poses) (d), audio features (32)] per frame.
  static torch::Tensor assemble_context(const torch::Tensor& seed_latent, const torch::Tensor& audio_features) {
    return torch::cat({seed_latent, audio_features}, -1);
  }
  // null_cond_emb repeated to batch × frames × (d + 32).
  torch::Tensor null_context(int64_t batch, int64_t frames) const {
    return null_cond_emb.unsqueeze(1).expand({batch, frames, -1});
  }

  // The official objective for one batch: x0 = quant_conv(E(x)) (B×T×d), t in
  // 1..S per sample, eps the forward-process noise, and `drop_condition` (B
  // bools) replacing a sample's whole context by the null embedding
  // (classifier-free training). The mean squared error of the network's
  // output against what `prediction` names: ε, x0 or v.
  torch::Tensor loss(const torch::Tensor& x0, const torch::Tensor& context, const torch::Tensor& t,
                     const torch::Tensor& eps, const torch::Tensor& drop_condition);

  // The network's time input for step t: β_t · time_input_scale.
  torch::Tensor time_input(const torch::Tensor& t) const {
    return diffusion_net->var_sched->betas.index_select(0, t) * time_input_scale;
  }
  // ε implied by a network output at x_t, step t (a tensor of B steps).
  torch::Tensor eps_from_output(const torch::Tensor& output, const torch::Tensor& x_t, const torch::Tensor& t) const;

  ModelDims dims;
  double time_input_scale = 1.0;  // manifest diffusion.time_input_scale
  DiffusionPrediction prediction = DiffusionPrediction::kEpsilon;  // manifest diffusion.prediction
  AudioEncoder audio_encoder{nullptr};
  torch::Tensor null_cond_emb;  // 1 × (d + 32)
  DiffusionNet diffusion_net{nullptr};
};
TORCH_MODULE(LatentDiffusion);

}  // namespace c2g2::model

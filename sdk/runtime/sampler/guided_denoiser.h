// ε prediction with classifier-free guidance, as the official sampler runs it:
// one network call on a doubled batch whose first half is unconditional,
// then e = e_u + w·(e_c − e_u). A network that predicts x0 or v is guided the
// same way and its result turned into ε.
#pragma once

#include <torch/torch.h>

#include "model/latent_diffusion.h"
#include "sampler/device_noise_predictor.h"
#include "sampler/fast_noise_predictor.h"

namespace c2g2::sampler {

class GuidedDenoiser {
 public:
  // `context` B×T×(d+32); the unconditional half uses the model's null embedding.
  // With `fast`, the network runs through that FastNoisePredictor (the same ε
  // to float rounding, several times faster) instead of the libtorch module.
  // It is prepared for this context, so one predictor serves many windows in
  // turn (packing its weights costs milliseconds); the denoiser then must not
  // be called from two threads at once.
  // With `device`, it runs on that device's copy of the network instead.
  GuidedDenoiser(const model::LatentDiffusion& ldm, torch::Tensor context, double guidance_scale,
                 FastNoisePredictor* fast = nullptr, const DeviceNoisePredictor* device = nullptr);

  // Returns the guided ε for x_t at step t; `raw_out` (optional) receives the
  // 2B-batch network output [unconditional; conditional] (x0 or v for a
  // network that predicts those).
  torch::Tensor operator()(const torch::Tensor& x_t, int64_t t, const torch::Tensor& betas,
                           torch::Tensor* raw_out = nullptr) const;

  int64_t batch() const { return batch_; }

 private:
  torch::Tensor as_eps(const torch::Tensor& guided, const torch::Tensor& x_t, int64_t t) const;

  model::LatentDiffusion ldm_;
  torch::Tensor doubled_context_;
  double guidance_;
  int64_t batch_;
  FastNoisePredictor* fast_;
  const DeviceNoisePredictor* device_;
  torch::Tensor device_context_;  // doubled_context_ on device_
};

}  // namespace c2g2::sampler

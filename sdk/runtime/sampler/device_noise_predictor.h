// The noise predictor on a CUDA GPU: a copy of the module's weights moved
// there once per run. The sampler's arithmetic stays on the CPU; each call
// moves x_t and β there and ε back (2 × 34 × d floats each way, little
// beside the network), and the window's context is moved once.
// Built and compiled with every libtorch; runs only where libtorch has CUDA.
#pragma once

#include <torch/torch.h>

#include "model/model_dims.h"
#include "model/noise_predictor.h"

namespace c2g2::sampler {

class DeviceNoisePredictor {
 public:
  DeviceNoisePredictor(const model::NoisePredictorImpl& net, const model::ModelDims& dims, torch::Device device);

  const torch::Device& device() const { return device_; }
  // Arguments on the CPU except `device_context` (on device(), from
  // to_device); the result on the CPU.
  torch::Tensor forward(const torch::Tensor& x_t, const torch::Tensor& beta, const torch::Tensor& device_context) const;
  torch::Tensor to_device(const torch::Tensor& t) const { return t.to(device_); }

 private:
  torch::Device device_;
  model::NoisePredictor net_{nullptr};
};

}  // namespace c2g2::sampler

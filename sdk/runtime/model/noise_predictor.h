// The latent-diffusion noise predictor (the code's TransformerModel): per-frame
// input [x_t, β, sin β, cos β, context] → Linear → + positional table →
// 4 + 4 pre-norm transformer blocks (each group followed by LN) →
// Linear-identity-Linear head. Predicts ε for the 34 latent frames.
#pragma once

#include <torch/torch.h>

#include "model/layers.h"
#include "model/model_dims.h"

namespace c2g2::model {

struct NoisePredictorImpl : torch::nn::Module {
  explicit NoisePredictorImpl(const ModelDims& dims);

  // x_t B×T×d, beta B (the variance β_t, not t), context B×T×(d+32).
  torch::Tensor forward(const torch::Tensor& x_t, const torch::Tensor& beta, const torch::Tensor& context);
  // The concatenated network input before the first Linear (diagnostics).
  static torch::Tensor assemble_input(const torch::Tensor& x_t, const torch::Tensor& beta, const torch::Tensor& context);

  torch::Tensor pos_embedding;
  torch::nn::Linear linear{nullptr};
  torch::nn::ModuleList blocks, decoder_blocks;
  torch::nn::LayerNorm norm{nullptr}, decoder_norm{nullptr};
  LinearIdentityLinear out{nullptr};
};
TORCH_MODULE(NoisePredictor);

}  // namespace c2g2::model

#include "model/noise_predictor.h"

namespace c2g2::model {

NoisePredictorImpl::NoisePredictorImpl(const ModelDims& dims) {
  const int64_t hidden = dims.diff_hidden;
  pos_embedding = register_parameter("pos_embedding", torch::randn({1, dims.frames, hidden}));
  linear = register_module("linear", torch::nn::Linear(dims.net_input_dim(), hidden));
  blocks = register_module("blocks", torch::nn::ModuleList());
  for (int64_t i = 0; i < dims.diff_depth; ++i) blocks->push_back(TransformerBlock(hidden, dims.diff_heads));
  norm = register_module("norm", make_layer_norm(hidden));
  decoder_blocks = register_module("decoder_blocks", torch::nn::ModuleList());
  for (int64_t i = 0; i < dims.diff_decoder_depth; ++i)
    decoder_blocks->push_back(TransformerBlock(hidden, dims.diff_heads));
  decoder_norm = register_module("decoder_norm", make_layer_norm(hidden));
  out = register_module("out", LinearIdentityLinear(hidden, hidden / 2, dims.latent_dim));
  init_transformer_weights(*this);
}

torch::Tensor NoisePredictorImpl::assemble_input(const torch::Tensor& x_t, const torch::Tensor& beta,
                                                 const torch::Tensor& context) {
  torch::Tensor b = beta.view({-1, 1, 1});
  torch::Tensor time = torch::cat({b, torch::sin(b), torch::cos(b)}, -1).expand({-1, x_t.size(1), -1});
  return torch::cat({x_t, time, context}, -1);
}

torch::Tensor NoisePredictorImpl::forward(const torch::Tensor& x_t, const torch::Tensor& beta,
                                          const torch::Tensor& context) {
  torch::Tensor h = linear(assemble_input(x_t, beta, context)) + pos_embedding;
  for (const auto& b : *blocks) h = b->as<TransformerBlockImpl>()->forward(h);
  h = norm(h);
  for (const auto& b : *decoder_blocks) h = b->as<TransformerBlockImpl>()->forward(h);
  return out(decoder_norm(h));
}

}  // namespace c2g2::model

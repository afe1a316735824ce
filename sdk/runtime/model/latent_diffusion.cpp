#include "model/latent_diffusion.h"

namespace c2g2::model {

DiffusionNetImpl::DiffusionNetImpl(const ModelDims& dims, int64_t num_steps) {
  net = register_module("net", NoisePredictor(dims));
  var_sched = register_module("var_sched", VarianceSchedule(num_steps));
}

LatentDiffusionImpl::LatentDiffusionImpl(const ModelDims& d, int64_t num_steps) : dims(d) {
  audio_encoder = register_module("audio_encoder", AudioEncoder());
  null_cond_emb = register_parameter("null_cond_emb", torch::randn({1, d.context_dim()}));
  diffusion_net = register_module("diffusion_net", DiffusionNet(d, num_steps));
}

torch::Tensor LatentDiffusionImpl::loss(const torch::Tensor& x0, const torch::Tensor& context, const torch::Tensor& t,
                                        const torch::Tensor& eps, const torch::Tensor& drop_condition) {
  const auto& sched = diffusion_net->var_sched;
  torch::Tensor abar = sched->alpha_bars.index_select(0, t);
  torch::Tensor c0 = torch::sqrt(abar).view({-1, 1, 1});
  torch::Tensor c1 = torch::sqrt(1 - abar).view({-1, 1, 1});
  torch::Tensor x_t = c0 * x0 + c1 * eps;
  torch::Tensor ctx = torch::where(drop_condition.view({-1, 1, 1}), null_context(x0.size(0), x0.size(1)), context);
  // x0's type also when the trainer runs the network under bfloat16 autocast
  torch::Tensor predicted = diffusion_net->net(x_t, time_input(t), ctx).to(x0.scalar_type());
  torch::Tensor target = eps;
  if (prediction == DiffusionPrediction::kSample) target = x0;
  if (prediction == DiffusionPrediction::kVelocity) target = c0 * eps - c1 * x0;
  return torch::mse_loss(predicted.reshape({-1, dims.latent_dim}), target.reshape({-1, dims.latent_dim}));
}

torch::Tensor LatentDiffusionImpl::eps_from_output(const torch::Tensor& output, const torch::Tensor& x_t,
                                                   const torch::Tensor& t) const {
  if (prediction == DiffusionPrediction::kEpsilon) return output;
  torch::Tensor abar = diffusion_net->var_sched->alpha_bars.index_select(0, t).view({-1, 1, 1}).to(x_t.dtype());
  if (prediction == DiffusionPrediction::kVelocity) return torch::sqrt(1 - abar) * x_t + torch::sqrt(abar) * output;
  return (x_t - torch::sqrt(abar) * output) / torch::sqrt(1 - abar);
}

}  // namespace c2g2::model

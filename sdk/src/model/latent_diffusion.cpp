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
  torch::Tensor beta = sched->betas.index_select(0, t);
  torch::Tensor predicted = diffusion_net->net(x_t, beta, ctx);
  return torch::mse_loss(predicted.reshape({-1, dims.latent_dim}), eps.reshape({-1, dims.latent_dim}));
}

}  // namespace c2g2::model

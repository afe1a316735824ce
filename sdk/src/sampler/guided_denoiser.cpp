#include "sampler/guided_denoiser.h"

namespace c2g2::sampler {

GuidedDenoiser::GuidedDenoiser(const model::LatentDiffusion& ldm, torch::Tensor context, double guidance_scale)
    : net_(ldm->diffusion_net->net), guidance_(guidance_scale), batch_(context.size(0)) {
  doubled_context_ = torch::cat({ldm->null_context(batch_, context.size(1)), context});
}

torch::Tensor GuidedDenoiser::operator()(const torch::Tensor& x_t, int64_t t, const torch::Tensor& betas,
                                         torch::Tensor* raw_out) const {
  torch::Tensor beta = betas.index({t}).expand({2 * batch_});
  torch::Tensor out = net_.ptr()->forward(torch::cat({x_t, x_t}), beta, doubled_context_);
  if (raw_out) *raw_out = out;
  torch::Tensor e_u = out.slice(0, 0, batch_), e_c = out.slice(0, batch_, 2 * batch_);
  return e_u + guidance_ * (e_c - e_u);
}

}  // namespace c2g2::sampler

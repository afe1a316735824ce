#include "sampler/guided_denoiser.h"

#include <vector>

#include "core/error.h"

namespace c2g2::sampler {

GuidedDenoiser::GuidedDenoiser(const model::LatentDiffusion& ldm, torch::Tensor context, double guidance_scale,
                               FastNoisePredictor* fast)
    : net_(ldm->diffusion_net->net), guidance_(guidance_scale), batch_(context.size(0)), fast_(fast) {
  doubled_context_ = torch::cat({ldm->null_context(batch_, context.size(1)), context});
  if (fast_) {
    const torch::Tensor c = doubled_context_.to(torch::kFloat).contiguous();
    fast_->prepare(c.data_ptr<float>(), 2 * batch_);
  }
}

torch::Tensor GuidedDenoiser::operator()(const torch::Tensor& x_t, int64_t t, const torch::Tensor& betas,
                                         torch::Tensor* raw_out) const {
  if (fast_) {
    const torch::Tensor x = x_t.to(torch::kFloat).contiguous();
    if (x.dim() != 3 || x.size(0) != batch_ || x.size(1) != fast_->frames() || x.size(2) != fast_->latent_dim())
      fail(ErrorCode::kInvalidArgument, "guided denoiser: x_t does not match the context's batch and the model");
    torch::Tensor eps = torch::empty_like(x);
    torch::Tensor raw = raw_out ? torch::empty({2 * batch_, x.size(1), x.size(2)}) : torch::Tensor();
    const std::vector<float> beta(batch_, betas[t].item<float>());
    fast_->guided_eps(x.data_ptr<float>(), beta.data(), static_cast<float>(guidance_), eps.data_ptr<float>(),
                      raw_out ? raw.data_ptr<float>() : nullptr);
    if (raw_out) *raw_out = raw;
    return eps;
  }
  torch::Tensor beta = betas.index({t}).expand({2 * batch_});
  torch::Tensor out = net_.ptr()->forward(torch::cat({x_t, x_t}), beta, doubled_context_);
  if (raw_out) *raw_out = out;
  torch::Tensor e_u = out.slice(0, 0, batch_), e_c = out.slice(0, batch_, 2 * batch_);
  return e_u + guidance_ * (e_c - e_u);
}

}  // namespace c2g2::sampler

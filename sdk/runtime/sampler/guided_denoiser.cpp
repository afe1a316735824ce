#include "sampler/guided_denoiser.h"

#include <vector>

#include "core/error.h"

namespace c2g2::sampler {

GuidedDenoiser::GuidedDenoiser(const model::LatentDiffusion& ldm, torch::Tensor context, double guidance_scale,
                               FastNoisePredictor* fast, const DeviceNoisePredictor* device)
    : ldm_(ldm), guidance_(guidance_scale), batch_(context.size(0)), fast_(fast), device_(device) {
  doubled_context_ = torch::cat({ldm->null_context(batch_, context.size(1)), context});
  if (device_) device_context_ = device_->to_device(doubled_context_);
  if (fast_) {
    const torch::Tensor c = doubled_context_.to(torch::kFloat).contiguous();
    fast_->prepare(c.data_ptr<float>(), 2 * batch_);
  }
}

torch::Tensor GuidedDenoiser::operator()(const torch::Tensor& x_t, int64_t t, const torch::Tensor& betas,
                                         torch::Tensor* raw_out) const {
  // One value for both paths (β_t · s in double, exact before rounding).
  const double time_input = betas[t].item<double>() * ldm_->time_input_scale;
  if (fast_) {
    const torch::Tensor x = x_t.to(torch::kFloat).contiguous();
    if (x.dim() != 3 || x.size(0) != batch_ || x.size(1) != fast_->frames() || x.size(2) != fast_->latent_dim())
      fail(ErrorCode::kInvalidArgument, "guided denoiser: x_t does not match the context's batch and the model");
    torch::Tensor eps = torch::empty_like(x);
    torch::Tensor raw = raw_out ? torch::empty({2 * batch_, x.size(1), x.size(2)}) : torch::Tensor();
    const std::vector<float> beta(batch_, static_cast<float>(time_input));
    fast_->guided_eps(x.data_ptr<float>(), beta.data(), static_cast<float>(guidance_), eps.data_ptr<float>(),
                      raw_out ? raw.data_ptr<float>() : nullptr);
    if (raw_out) *raw_out = raw;
    return as_eps(eps, x_t, t);
  }
  torch::Tensor beta = torch::full({2 * batch_}, time_input, betas.options());
  torch::Tensor out = device_ ? device_->forward(torch::cat({x_t, x_t}), beta, device_context_)
                              : ldm_->diffusion_net->net.ptr()->forward(torch::cat({x_t, x_t}), beta, doubled_context_);
  if (raw_out) *raw_out = out;
  torch::Tensor e_u = out.slice(0, 0, batch_), e_c = out.slice(0, batch_, 2 * batch_);
  return as_eps(e_u + guidance_ * (e_c - e_u), x_t, t);
}

// Guidance is linear and x0 ↔ ε (v ↔ ε) is affine at a fixed x_t, so guiding
// the network output and converting equals converting both halves, then guiding.
torch::Tensor GuidedDenoiser::as_eps(const torch::Tensor& guided, const torch::Tensor& x_t, int64_t t) const {
  if (ldm_->prediction == DiffusionPrediction::kEpsilon) return guided;
  return ldm_->eps_from_output(guided, x_t, torch::full({x_t.size(0)}, t, torch::kInt64));
}

}  // namespace c2g2::sampler

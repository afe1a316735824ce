#include "sampler/reverse_step.h"

#include "core/error.h"

namespace c2g2::sampler {

void report_progress(const StepHooks* hooks, int64_t done, int64_t total) {
  if (hooks && hooks->progress && !hooks->progress(done, total)) fail(ErrorCode::kCancelled, "generation cancelled");
}

torch::Tensor impose_known(const RepaintTarget& target, const torch::Tensor& x_t, const torch::Tensor& alpha_bar,
                           model::NoiseSource& noise) {
  torch::Tensor e_gt = noise.randn(target.latent.sizes());
  torch::Tensor known = torch::sqrt(alpha_bar) * target.latent + torch::sqrt(1 - alpha_bar) * e_gt;
  return target.mask * known + (1 - target.mask) * x_t;
}

torch::Tensor observed_eps(const GuidedDenoiser& denoiser, const torch::Tensor& x_t, int64_t t,
                           const torch::Tensor& betas, const StepHooks* hooks) {
  const bool observe = hooks && hooks->trajectory;
  torch::Tensor raw;
  torch::Tensor eps = denoiser(x_t, t, betas, observe ? &raw : nullptr);
  if (observe) hooks->trajectory(t, x_t, raw);
  return eps;
}

}  // namespace c2g2::sampler

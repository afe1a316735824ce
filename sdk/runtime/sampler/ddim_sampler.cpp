#include "sampler/ddim_sampler.h"

#include <cmath>

#include "core/error.h"

namespace c2g2::sampler {

std::vector<int64_t> ddim_timesteps(int64_t schedule_steps, int64_t steps) {
  if (steps < 1 || steps > schedule_steps)
    fail(ErrorCode::kInvalidArgument, "DDIM steps must be between 1 and " + std::to_string(schedule_steps) +
                                          ", got " + std::to_string(steps));
  std::vector<int64_t> ts;
  for (int64_t i = steps - 1; i >= 0; --i)
    ts.push_back(1 + (i * schedule_steps) / steps);  // evenly spaced, starting at 1
  return ts;
}

torch::Tensor sample_ddim(const GuidedDenoiser& denoiser, const model::VarianceScheduleImpl& schedule,
                          at::IntArrayRef latent_shape, int64_t steps, double eta, model::NoiseSource& noise,
                          const RepaintTarget* repaint, const StepHooks* hooks) {
  if (!(eta >= 0.0 && eta <= 1.0)) fail(ErrorCode::kInvalidArgument, "DDIM eta must be in [0, 1]");
  const std::vector<int64_t> ts = ddim_timesteps(schedule.num_steps, steps);
  auto abar = schedule.alpha_bars.accessor<float, 1>();
  torch::Tensor x_t = noise.randn(latent_shape);
  for (size_t i = 0; i < ts.size(); ++i) {
    report_progress(hooks, static_cast<int64_t>(i), steps);
    const int64_t t = ts[i];
    const int64_t prev = i + 1 < ts.size() ? ts[i + 1] : 0;  // ᾱ_0 = 1
    const double a_t = abar[t], a_prev = abar[prev];
    const int64_t passes = repaint && prev > 0 ? repaint->passes : 1;
    for (int64_t pass = 0; pass < passes; ++pass) {
      if (pass > 0) {
        // Back from ᾱ_prev to ᾱ_t: q(x_t | x_prev), a fresh draw.
        const double back = a_t / a_prev;
        x_t = std::sqrt(back) * x_t + std::sqrt(1 - back) * noise.randn(latent_shape);
      }
      if (repaint) x_t = impose_known(*repaint, x_t, schedule.alpha_bars[t], noise);
      torch::Tensor eps = observed_eps(denoiser, x_t, t, schedule.betas, hooks);
      torch::Tensor x0 = (x_t - std::sqrt(1 - a_t) * eps) / std::sqrt(a_t);
      const double sigma = eta * std::sqrt((1 - a_prev) / (1 - a_t) * (1 - a_t / a_prev));
      const double direction = std::sqrt(std::max(0.0, 1 - a_prev - sigma * sigma));
      x_t = std::sqrt(a_prev) * x0 + direction * eps;
      if (sigma > 0 && prev > 0) x_t = x_t + sigma * noise.randn(latent_shape);
    }
  }
  report_progress(hooks, steps, steps);
  return x_t;
}

}  // namespace c2g2::sampler

#include "sampler/ddpm_sampler.h"

#include <cmath>

#include "core/error.h"

namespace c2g2::sampler {
namespace {

// DiffGesture's "thresholding + smoothing": below t0 the per-step noise is
// replaced by z0 + z_n with a shared z0 ~ a·N(0,1) and per-frame z_n ~
// √(1−a²)·N(0,1), a = (t − t0)²/t0². The per-element variance stays 1.
torch::Tensor correlated_noise(at::IntArrayRef shape, int64_t t, int64_t t0, model::NoiseSource& noise) {
  const double a = static_cast<double>((t - t0) * (t - t0)) / static_cast<double>(t0 * t0);
  const double rest = std::sqrt(1.0 - a * a);
  const int64_t batch = shape[0], frames = shape[1], width = shape[2];
  torch::Tensor z0 = a * noise.randn({batch, 1, width});
  torch::Tensor z = torch::empty({batch, frames, width});
  for (int64_t n = 0; n < frames; ++n) z.slice(1, n, n + 1).copy_(rest * noise.randn({batch, 1, width}) + z0);
  return z;
}

}  // namespace

torch::Tensor sample_ddpm(const GuidedDenoiser& denoiser, const model::VarianceScheduleImpl& schedule,
                          at::IntArrayRef latent_shape, model::NoiseSource& noise, const DdpmOptions& options,
                          const RepaintTarget* repaint, const StepHooks* hooks) {
  if (repaint && repaint->passes != 1)
    fail(ErrorCode::kInternal, "RePaint resampling is DDIM's: DDPM runs each step once");
  const int64_t steps = schedule.num_steps;
  torch::Tensor x_t = noise.randn(latent_shape);
  for (int64_t t = steps; t >= 1; --t) {
    report_progress(hooks, steps - t, steps);
    torch::Tensor z = t > 1 ? noise.randn(latent_shape) : torch::zeros(latent_shape);
    const torch::Tensor alpha = schedule.alphas[t];
    const torch::Tensor alpha_bar = schedule.alpha_bars[t];
    const torch::Tensor sigma = schedule.sigmas_inflex[t];
    if (repaint) x_t = impose_known(*repaint, x_t, alpha_bar, noise);
    torch::Tensor eps = observed_eps(denoiser, x_t, t, schedule.betas, hooks);
    if (t > 1 && t < options.smoothing_t0) z = correlated_noise(latent_shape, t, options.smoothing_t0, noise);
    const torch::Tensor c0 = 1.0 / torch::sqrt(alpha);
    const torch::Tensor c1 = (1 - alpha) / torch::sqrt(1 - alpha_bar);
    x_t = c0 * (x_t - c1 * eps) + sigma * z;
  }
  report_progress(hooks, steps, steps);
  return x_t;
}

}  // namespace c2g2::sampler

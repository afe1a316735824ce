#include "model/variance_schedule.h"

namespace c2g2::model {

VarianceScheduleImpl::VarianceScheduleImpl(int64_t steps, double beta_1, double beta_T) : num_steps(steps) {
  torch::Tensor b = torch::cat({torch::zeros({1}), torch::linspace(beta_1, beta_T, steps)});
  torch::Tensor a = 1 - b;
  // Sequential float32 accumulation of log α, as the reference's loop does.
  torch::Tensor log_a = torch::log(a);
  auto acc = log_a.accessor<float, 1>();
  for (int64_t i = 1; i <= steps; ++i) acc[i] += acc[i - 1];
  torch::Tensor abar = log_a.exp();
  torch::Tensor sig_inflex = torch::zeros_like(b);
  for (int64_t i = 1; i <= steps; ++i)
    sig_inflex[i] = ((1 - abar[i - 1]) / (1 - abar[i])) * b[i];
  sig_inflex = torch::sqrt(sig_inflex);
  betas = register_buffer("betas", b);
  alphas = register_buffer("alphas", a);
  alpha_bars = register_buffer("alpha_bars", abar);
  sigmas_flex = register_buffer("sigmas_flex", torch::sqrt(b));
  sigmas_inflex = register_buffer("sigmas_inflex", sig_inflex);
}

}  // namespace c2g2::model

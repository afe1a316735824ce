// The DDPM variance schedule exactly as the reference builds it: a padding 0
// followed by S betas; ᾱ from a sequential float32 sum of log α.
#pragma once

#include <torch/torch.h>

namespace c2g2::model {

struct VarianceScheduleImpl : torch::nn::Module {
  // Linear betas from beta_1 to beta_T over `num_steps` steps.
  VarianceScheduleImpl(int64_t num_steps, double beta_1 = 1e-4, double beta_T = 0.02);

  int64_t num_steps;
  // Each num_steps + 1 long; index 0 is the padding entry.
  torch::Tensor betas, alphas, alpha_bars, sigmas_flex, sigmas_inflex;
};
TORCH_MODULE(VarianceSchedule);

}  // namespace c2g2::model

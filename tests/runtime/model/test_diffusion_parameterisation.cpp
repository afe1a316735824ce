// Our diffusion options beside the official ε network: a scaled time input
// and x0 ("sample") or v ("velocity") prediction, in the training loss and in
// the guided denoiser that every sampler calls, on both network paths.
#include <gtest/gtest.h>
#include <torch/torch.h>

#include "model/latent_diffusion.h"
#include "sampler/fast_noise_predictor.h"
#include "sampler/guided_denoiser.h"

namespace c2g2 {
namespace {

using model::LatentDiffusion;
using model::ModelDims;

constexpr double kGuidance = 1.15;

::testing::AssertionResult close(const torch::Tensor& a, const torch::Tensor& b, double tol) {
  const double worst = (a - b).abs().max().item<double>();
  if (worst <= tol) return ::testing::AssertionSuccess();
  return ::testing::AssertionFailure() << "max difference " << worst << " > " << tol;
}

LatentDiffusion make_ldm(DiffusionPrediction prediction, double time_scale, uint64_t seed) {
  torch::manual_seed(seed);
  LatentDiffusion ldm(ModelDims::ted_gesture(), 500);
  ldm->prediction = prediction;
  ldm->time_input_scale = time_scale;
  ldm->eval();
  return ldm;
}

TEST(DiffusionParameterisation, ExactOutputsGiveTheForwardProcessNoise) {
  torch::NoGradGuard no_grad;
  const torch::Tensor x0 = torch::randn({3, 34, 64}), eps = torch::randn({3, 34, 64});
  const torch::Tensor t = torch::tensor({1, 250, 500}, torch::kInt64);
  LatentDiffusion sample = make_ldm(DiffusionPrediction::kSample, 1.0, 1);
  const torch::Tensor abar = sample->diffusion_net->var_sched->alpha_bars.index_select(0, t).view({-1, 1, 1});
  const torch::Tensor x_t = torch::sqrt(abar) * x0 + torch::sqrt(1 - abar) * eps;
  // Exact x0 in, the noise that made x_t out (t = 1 divides by √β₁ = 0.01).
  EXPECT_TRUE(close(sample->eps_from_output(x0, x_t, t), eps, 2e-3));
  LatentDiffusion velocity = make_ldm(DiffusionPrediction::kVelocity, 1.0, 1);
  const torch::Tensor v = torch::sqrt(abar) * eps - torch::sqrt(1 - abar) * x0;
  EXPECT_TRUE(close(velocity->eps_from_output(v, x_t, t), eps, 1e-5));
  LatentDiffusion eps_net = make_ldm(DiffusionPrediction::kEpsilon, 1.0, 1);
  EXPECT_TRUE(close(eps_net->eps_from_output(x0, x_t, t), x0, 0.0)) << "an ε network's output is ε";
}

TEST(DiffusionParameterisation, LossTargetsAndTimeInput) {
  torch::NoGradGuard no_grad;
  const torch::Tensor x0 = torch::randn({4, 34, 64}), eps = torch::randn({4, 34, 64});
  const torch::Tensor context = torch::randn({4, 34, 64 + 32});
  const torch::Tensor t = torch::tensor({3, 100, 300, 500}, torch::kInt64);
  const torch::Tensor keep = torch::zeros({4}, torch::kBool);
  for (DiffusionPrediction p :
       {DiffusionPrediction::kEpsilon, DiffusionPrediction::kSample, DiffusionPrediction::kVelocity}) {
    SCOPED_TRACE(diffusion_prediction_name(p));
    LatentDiffusion ldm = make_ldm(p, 40.0, 2);
    const auto& sched = ldm->diffusion_net->var_sched;
    const torch::Tensor abar = sched->alpha_bars.index_select(0, t).view({-1, 1, 1});
    const torch::Tensor x_t = torch::sqrt(abar) * x0 + torch::sqrt(1 - abar) * eps;
    const torch::Tensor out = ldm->diffusion_net->net(x_t, sched->betas.index_select(0, t) * 40.0, context);
    const torch::Tensor target = p == DiffusionPrediction::kEpsilon  ? eps
                                 : p == DiffusionPrediction::kSample ? x0
                                                                     : torch::sqrt(abar) * eps - torch::sqrt(1 - abar) * x0;
    const double expected = torch::mse_loss(out, target).item<double>();
    EXPECT_NEAR(ldm->loss(x0, context, t, eps, keep).item<double>(), expected, 1e-6 * expected);
    // The unscaled β is a different input: the scale reaches the network.
    const torch::Tensor raw_beta = ldm->diffusion_net->net(x_t, sched->betas.index_select(0, t), context);
    EXPECT_GT((raw_beta - out).abs().max().item<double>(), 1e-3);
  }
}

TEST(DiffusionParameterisation, GuidedDenoiserGuidesTheSampleAndReturnsNoiseOnBothPaths) {
  torch::NoGradGuard no_grad;
  LatentDiffusion ldm = make_ldm(DiffusionPrediction::kSample, 40.0, 3);
  const auto& sched = ldm->diffusion_net->var_sched;
  const int64_t b = 2, t = 120;
  const torch::Tensor context = torch::randn({b, 34, 64 + 32});
  const torch::Tensor x_t = torch::randn({b, 34, 64});
  const torch::Tensor beta = (sched->betas[t] * 40.0).expand({2 * b});
  const torch::Tensor raw = ldm->diffusion_net->net(torch::cat({x_t, x_t}), beta,
                                                    torch::cat({ldm->null_context(b, 34), context}));
  const torch::Tensor x0_u = raw.slice(0, 0, b), x0_c = raw.slice(0, b, 2 * b);
  const torch::Tensor x0_guided = x0_u + kGuidance * (x0_c - x0_u);
  const double abar = sched->alpha_bars[t].item<double>();
  const torch::Tensor expected = (x_t - std::sqrt(abar) * x0_guided) / std::sqrt(1 - abar);

  sampler::GuidedDenoiser modules(ldm, context, kGuidance);
  torch::Tensor raw_out;
  EXPECT_TRUE(close(modules(x_t, t, sched->betas, &raw_out), expected, 1e-5));
  EXPECT_TRUE(close(raw_out, raw, 1e-6));

  sampler::FastNoisePredictor fast(*ldm->diffusion_net->net);
  sampler::GuidedDenoiser fused(ldm, context, kGuidance, &fast);
  EXPECT_TRUE(close(fused(x_t, t, sched->betas), expected, 1e-4));
}

}  // namespace
}  // namespace c2g2

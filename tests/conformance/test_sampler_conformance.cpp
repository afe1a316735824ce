// The full official sampling loops (500 steps, 50 steps, repainting) replayed
// with every recorded random draw, against the official trajectories.
#include <gtest/gtest.h>
#include <torch/torch.h>

#include <cstdio>

#include "golden_pack.h"
#include "golden_tensors.h"
#include "model/model_pack.h"
#include "model/latent_diffusion.h"
#include "model/speaker_decoder.h"
#include "model/vqvae.h"
#include "sampler/ddpm_sampler.h"
#include "test_paths.h"

namespace c2g2 {
namespace {

using model::ModelDims;
using test::all_close;
using test::equal_ints;
using test::golden;

constexpr double kGuidance = 1.15;

// Relative-to-maximum closeness, the acceptance for sampler latents.
::testing::AssertionResult close_to_max(const torch::Tensor& actual, const torch::Tensor& expected, double rel) {
  const double scale = expected.abs().max().item<double>();
  return all_close(actual, expected, rel * scale);
}

struct Replay {
  torch::Tensor final_latent;
  size_t draws_used = 0, draws_recorded = 0;
  int trajectory_checks = 0;
};

// `fast`: run the noise predictor through the fused kernels instead of the
// libtorch modules.
Replay replay(const SafetensorsFile& file, const model::ModelPack& m, const model::VarianceScheduleImpl& schedule,
              const sampler::RepaintTarget* repaint, bool fast = false) {
  torch::NoGradGuard no_grad;
  const torch::Tensor context = golden(file, "context.context");
  std::unique_ptr<sampler::FastNoisePredictor> fused;
  if (fast) fused = std::make_unique<sampler::FastNoisePredictor>(*m.ldm->diffusion_net->net);
  sampler::GuidedDenoiser denoiser(m.ldm, context, kGuidance, fused.get());
  model::RecordedNoise noise(test::recorded_draws(file));
  Replay r;
  sampler::StepHooks hooks;
  hooks.trajectory = [&](int64_t t, const torch::Tensor& x_t, const torch::Tensor& net_out) {
    char name[32];
    std::snprintf(name, sizeof name, "traj.x_t.%03lld", static_cast<long long>(t));
    if (!file.find(name)) return;
    EXPECT_TRUE(close_to_max(x_t, golden(file, name), 1e-5)) << name;
    std::snprintf(name, sizeof name, "traj.net_out.%03lld", static_cast<long long>(t));
    EXPECT_TRUE(all_close(net_out, golden(file, name), 1e-4, 1e-4)) << name;
    ++r.trajectory_checks;
  };
  r.final_latent = sampler::sample_ddpm(denoiser, schedule, {context.size(0), 34, 128}, noise, {}, repaint, &hooks);
  r.draws_used = noise.used();
  r.draws_recorded = noise.size();
  return r;
}

void expect_schedule_matches(const SafetensorsFile& file, const model::VarianceScheduleImpl& s) {
  EXPECT_TRUE(all_close(s.betas, golden(file, "schedule.betas"), 0, 0));
  EXPECT_TRUE(all_close(s.alphas, golden(file, "schedule.alphas"), 0, 0));
  EXPECT_TRUE(all_close(s.alpha_bars, golden(file, "schedule.alpha_bars"), 0, 0));
  EXPECT_TRUE(all_close(s.sigmas_flex, golden(file, "schedule.sigmas_flex"), 0, 0));
  EXPECT_TRUE(all_close(s.sigmas_inflex, golden(file, "schedule.sigmas_inflex"), 0, 0));
}

void expect_decoding_matches(const SafetensorsFile& file, const model::ModelPack& m, const torch::Tensor& our_final) {
  torch::NoGradGuard no_grad;
  const torch::Tensor final_latent = golden(file, "output.final_latent");
  // Decode the official x_0 to test decoding independently of sampler drift.
  model::QuantizeResult q = m.vqvae.ptr()->quantize_latent(final_latent);
  EXPECT_TRUE(equal_ints(q.code_idx, golden(file, "output.code_idx")));
  EXPECT_TRUE(equal_ints(m.vqvae.ptr()->quantize_latent(our_final).code_idx, golden(file, "output.code_idx")));
  EXPECT_TRUE(all_close(m.vqvae.ptr()->decode(q.quantized), golden(file, "output.dir_vec"), 1e-4));
}

class SamplerConformanceBothPaths : public ::testing::TestWithParam<bool> {};

TEST_P(SamplerConformanceBothPaths, Official500StepLoop) {
  C2G2_GOLDEN_OR_SKIP(dir);
  auto m = test::golden_model_pack(dir);
  const auto file = SafetensorsFile::open(dir + "/sampler_500.safetensors");
  const auto& schedule = *m->ldm->diffusion_net->var_sched;
  expect_schedule_matches(file, schedule);
  {
    torch::NoGradGuard no_grad;
    const torch::Tensor seed = golden(file, "input.pre_seq").slice(-1, 0, 126);
    torch::Tensor seed_latent = m->vqvae->encode_seed(seed);
    torch::Tensor audio = m->ldm->audio_encoder(golden(file, "input.wav"));
    EXPECT_TRUE(all_close(seed_latent, golden(file, "context.seed_latent"), 1e-5, 1e-5));
    EXPECT_TRUE(all_close(audio, golden(file, "context.audio_feat"), 1e-5, 1e-5));
    EXPECT_TRUE(all_close(m->ldm->null_context(1, 34), golden(file, "context.uncond"), 0, 0));
  }
  Replay r = replay(file, *m, schedule, nullptr, GetParam());
  EXPECT_EQ(r.draws_used, r.draws_recorded);
  EXPECT_EQ(r.draws_recorded, 1305u);
  EXPECT_EQ(r.trajectory_checks, 8);
  EXPECT_TRUE(close_to_max(r.final_latent, golden(file, "output.final_latent"), 1e-5));
  expect_decoding_matches(file, *m, r.final_latent);
}

TEST(SamplerConformance, Official500StepResultDecodedByTheSpeakerDecoder) {
  C2G2_GOLDEN_OR_SKIP(dir);
  torch::NoGradGuard no_grad;
  const auto file = SafetensorsFile::open(dir + "/sampler_500.safetensors");
  auto pack = test::golden_model_pack(dir);
  auto& srd = pack->srd;
  // Real-length mode quantises the diffusion latent with the SRD's own codebook.
  model::QuantizeResult q = srd->quantize_latent(golden(file, "output.final_latent"));
  torch::Tensor real = srd->decode(q.quantized, golden(file, "input.real_ref_frame"));
  EXPECT_TRUE(all_close(real, golden(file, "output.srd_real_dir_vec"), 1e-4));
}

TEST_P(SamplerConformanceBothPaths, Official50StepLoopBatchTwo) {
  C2G2_GOLDEN_OR_SKIP(dir);
  auto m = test::golden_model_pack(dir);
  const auto file = SafetensorsFile::open(dir + "/sampler_50.safetensors");
  model::VarianceSchedule schedule(50);
  expect_schedule_matches(file, *schedule);
  Replay r = replay(file, *m, *schedule, nullptr, GetParam());
  EXPECT_EQ(r.draws_used, r.draws_recorded);
  EXPECT_EQ(r.draws_recorded, 855u);
  EXPECT_EQ(r.trajectory_checks, 3);
  EXPECT_TRUE(close_to_max(r.final_latent, golden(file, "output.final_latent"), 1e-5));
  expect_decoding_matches(file, *m, r.final_latent);
}

TEST_P(SamplerConformanceBothPaths, OfficialRepaintLoop) {
  C2G2_GOLDEN_OR_SKIP(dir);
  auto m = test::golden_model_pack(dir);
  const auto file = SafetensorsFile::open(dir + "/repaint_50.safetensors");
  model::VarianceSchedule schedule(50);
  sampler::RepaintTarget target;
  {
    torch::NoGradGuard no_grad;
    target.latent = m->vqvae->encode(golden(file, "input.gt").unsqueeze(0));
  }
  EXPECT_TRUE(all_close(target.latent, golden(file, "context.gt_latent"), 1e-5, 1e-5));
  target.mask = golden(file, "input.mask");
  Replay r = replay(file, *m, *schedule, &target, GetParam());
  EXPECT_EQ(r.draws_used, r.draws_recorded);
  EXPECT_EQ(r.draws_recorded, 905u);
  EXPECT_EQ(r.trajectory_checks, 3);
  EXPECT_TRUE(close_to_max(r.final_latent, golden(file, "output.final_latent"), 1e-5));
  expect_decoding_matches(file, *m, r.final_latent);
}

INSTANTIATE_TEST_SUITE_P(ModulesAndFusedKernels, SamplerConformanceBothPaths, ::testing::Values(false, true),
                         [](const auto& info) { return info.param ? "fused" : "libtorch"; });

}  // namespace
}  // namespace c2g2

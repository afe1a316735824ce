// Audio encoder, context assembly, noise predictor ε (conditional,
// unconditional, guided) and the diffusion training loss against the official
// implementation's tensors.
#include <gtest/gtest.h>
#include <torch/torch.h>

#include "golden_pack.h"
#include "golden_tensors.h"
#include "model/model_pack.h"
#include "model/latent_diffusion.h"
#include "model/vqvae.h"
#include "test_paths.h"

namespace c2g2 {
namespace {

using model::ModelDims;
using test::all_close;
using test::golden;
using test::scalar_rel_close;

constexpr double kGuidance = 1.15;

TEST(AudioEncoderConformance, RawWaveformToFrameFeatures) {
  C2G2_GOLDEN_OR_SKIP(dir);
  torch::NoGradGuard no_grad;
  const auto file = SafetensorsFile::open(dir + "/audio_encoder.safetensors");
  model::AudioEncoder enc;
  model::StateDictLoader loader(file);
  loader.load(*enc, "model.");
  loader.expect_all_used_under("model.");
  enc->eval();
  torch::Tensor block3;
  torch::Tensor feat = enc(golden(file, "input.wav"), &block3);
  EXPECT_TRUE(all_close(block3, golden(file, "output.block3"), 1e-5, 1e-5));
  EXPECT_TRUE(all_close(feat, golden(file, "output.feat"), 1e-5, 1e-5));
}

TEST(NoisePredictorConformance, ContextAssembly) {
  C2G2_GOLDEN_OR_SKIP(dir);
  torch::NoGradGuard no_grad;
  const auto file = SafetensorsFile::open(dir + "/noise_predictor.safetensors");
  auto m = test::golden_model_pack(dir);
  const torch::Tensor pre_seq = golden(file, "input.pre_seq");
  // The indicator channel is dropped; the whole zero-padded 34-frame seed goes
  // through the encoder alone (no quant_conv).
  torch::Tensor seed_latent = m->vqvae->encode_seed(pre_seq.slice(-1, 0, 126));
  EXPECT_TRUE(all_close(seed_latent, golden(file, "output.seed_latent"), 1e-5, 1e-5));
  torch::Tensor audio = m->ldm->audio_encoder(golden(file, "input.wav"));
  EXPECT_TRUE(all_close(audio, golden(file, "output.audio_feat"), 1e-5, 1e-5));
  torch::Tensor context = model::LatentDiffusionImpl::assemble_context(seed_latent, audio);
  EXPECT_TRUE(all_close(context, golden(file, "output.context"), 1e-5, 1e-5));
  EXPECT_TRUE(all_close(m->ldm->null_context(1, 34), golden(file, "output.uncond_context"), 0, 0));
}

TEST(NoisePredictorConformance, ConditionalUnconditionalAndGuidedEpsilon) {
  C2G2_GOLDEN_OR_SKIP(dir);
  torch::NoGradGuard no_grad;
  const auto file = SafetensorsFile::open(dir + "/noise_predictor.safetensors");
  auto m = test::golden_model_pack(dir);
  model::NoisePredictor net = m->ldm->diffusion_net->net;
  const torch::Tensor x_t = golden(file, "input.x_t");
  const torch::Tensor context = golden(file, "output.context");
  // The network is conditioned on β_t, not on t.
  torch::Tensor beta = m->ldm->diffusion_net->var_sched->betas.index_select(0, golden(file, "input.t"));
  EXPECT_TRUE(all_close(beta, golden(file, "input.beta"), 0, 0));

  EXPECT_TRUE(all_close(model::NoisePredictorImpl::assemble_input(x_t, beta, context),
                        golden(file, "output.net_in_cond"), 0, 0));
  torch::Tensor eps_c = net(x_t, beta, context);
  torch::Tensor eps_u = net(x_t, beta, m->ldm->null_context(2, 34));
  EXPECT_TRUE(all_close(eps_c, golden(file, "output.eps_cond"), 1e-5, 1e-5));
  EXPECT_TRUE(all_close(eps_u, golden(file, "output.eps_uncond"), 1e-5, 1e-5));

  // The official doubled batch: unconditional half first.
  torch::Tensor both = net(torch::cat({x_t, x_t}), torch::cat({beta, beta}),
                           torch::cat({m->ldm->null_context(2, 34), context}));
  EXPECT_TRUE(all_close(both.slice(0, 0, 2), golden(file, "output.eps_uncond_batched"), 1e-5, 1e-5));
  EXPECT_TRUE(all_close(both.slice(0, 2, 4), golden(file, "output.eps_cond_batched"), 1e-5, 1e-5));
  torch::Tensor guided = eps_u + kGuidance * (eps_c - eps_u);
  EXPECT_TRUE(all_close(guided, golden(file, "output.eps_cfg"), 1e-5, 1e-5));
}

TEST(NoisePredictorConformance, DiffusionTrainingLoss) {
  C2G2_GOLDEN_OR_SKIP(dir);
  const auto file = SafetensorsFile::open(dir + "/noise_predictor.safetensors");
  auto m = test::golden_model_pack(dir);
  torch::Tensor x0, seed_latent;
  {
    torch::NoGradGuard no_grad;  // the VQ-VAE is frozen in eval mode
    x0 = m->vqvae->encode(golden(file, "input.x"));
    seed_latent = m->vqvae->encode_seed(golden(file, "input.pre_seq").slice(-1, 0, 126));
  }
  m->ldm->train();  // the audio encoder's BatchNorm uses batch statistics here
  torch::Tensor audio = m->ldm->audio_encoder(golden(file, "input.wav"));
  torch::Tensor context = model::LatentDiffusionImpl::assemble_context(seed_latent, audio);
  torch::Tensor drop = golden(file, "input.train_cfg_uniform") < 0.1;
  torch::Tensor loss = m->ldm->loss(x0, context, golden(file, "input.train_t"), golden(file, "noise.train_e_rand"), drop);
  EXPECT_TRUE(scalar_rel_close(loss, golden(file, "output.train_loss"), 1e-6));
  loss.backward();
  EXPECT_GT(m->ldm->null_cond_emb.grad().abs().sum().item<double>(), 0.0);  // sample 0 used the null context
  EXPECT_GT(m->ldm->audio_encoder->feat_extractor->parameters()[0].grad().abs().sum().item<double>(), 0.0);
}

}  // namespace
}  // namespace c2g2

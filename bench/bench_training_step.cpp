// Training cost on the CPU: one diffusion training step of the default model's
// widths (audio encoder, noise predictor, backward, Adam) at batch 32 and 64,
// also with the audio encoder frozen (recipe audio_encoder_steps: its features
// computed once) and with the noise predictor under bfloat16 autocast (recipe
// noise_predictor_precision), and the audio encoder alone, for 1 and 2
// threads. The weights and data are random: the cost does not depend on their
// values.
#include <benchmark/benchmark.h>
#include <torch/torch.h>

#include <string>

#include "model/audio_encoder.h"
#include "model/latent_diffusion.h"
#include "training/bfloat16_autocast.h"

namespace c2g2 {
namespace {

void label(benchmark::State& state, const std::string& what, int threads) {
  state.SetLabel(what + ", " + std::to_string(threads) + " thread" + (threads > 1 ? "s" : ""));
  state.counters["threads"] = threads;
}

// Args: batch, threads, whether the audio encoder trains, whether the noise
// predictor runs under bfloat16 autocast. The default recipe's widths: latent
// 64, noise predictor 128 wide with 3 + 3 blocks and 4 heads; x0 prediction.
void BM_LdmTrainingStep(benchmark::State& state) {
  const int64_t batch = state.range(0);
  const int threads = static_cast<int>(state.range(1));
  const bool encoder_trains = state.range(2) != 0;
  const bool bfloat16 = state.range(3) != 0;
  torch::set_num_threads(threads);
  torch::manual_seed(2);
  model::ModelDims d = model::ModelDims::ted_expressive();
  d.vq_hidden = d.latent_dim = 64;
  d.diff_hidden = 128;
  d.diff_depth = d.diff_decoder_depth = 3;
  d.diff_heads = 4;
  model::LatentDiffusion ldm(d);
  ldm->prediction = DiffusionPrediction::kSample;
  ldm->time_input_scale = 100.0;
  ldm->train();
  torch::optim::Adam adam(ldm->parameters(), torch::optim::AdamOptions(5e-4));
  const torch::Tensor x0 = torch::randn({batch, d.frames, d.latent_dim});
  const torch::Tensor seed = torch::randn({batch, d.frames, d.latent_dim});
  const torch::Tensor audio = 0.1 * torch::randn({batch, 36267});
  torch::Tensor frozen_features;
  if (!encoder_trains) {  // as the trainer freezes it
    ldm->audio_encoder->eval();
    for (auto& p : ldm->audio_encoder->parameters()) p.set_requires_grad(false);
    torch::NoGradGuard no_grad;
    frozen_features = ldm->audio_encoder(audio);
  }
  for (auto _ : state) {
    const torch::Tensor features = encoder_trains ? ldm->audio_encoder(audio) : frozen_features;
    const torch::Tensor context = model::LatentDiffusionImpl::assemble_context(seed, features);
    const torch::Tensor t = torch::randint(1, 501, {batch}, torch::kInt64);
    torch::Tensor loss;
    {
      Bfloat16Autocast autocast(bfloat16);
      loss = ldm->loss(x0, context, t, torch::randn_like(x0), torch::rand({batch}) < 0.1);
    }
    adam.zero_grad();
    loss.backward();
    adam.step();
  }
  state.counters["clips/s"] = benchmark::Counter(static_cast<double>(batch * state.iterations()), benchmark::Counter::kIsRate);
  label(state,
        "batch " + std::to_string(batch) + (encoder_trains ? "" : ", audio encoder frozen") +
            (bfloat16 ? ", noise predictor bfloat16" : ""),
        threads);
}
BENCHMARK(BM_LdmTrainingStep)
    ->ArgsProduct({{32, 64}, {1, 2}, {1, 0}, {0, 1}})
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime();

// Args: threads. The raw-waveform audio encoder alone, forward and backward
// at batch 64: the part of a step the strided convolutions take.
void BM_AudioEncoderForwardBackward(benchmark::State& state) {
  const int threads = static_cast<int>(state.range(0));
  torch::set_num_threads(threads);
  torch::manual_seed(3);
  model::AudioEncoder encoder;
  encoder->train();
  const torch::Tensor audio = 0.1 * torch::randn({64, 36267});
  for (auto _ : state) {
    encoder->zero_grad();
    encoder(audio).sum().backward();
  }
  label(state, "batch 64", threads);
}
BENCHMARK(BM_AudioEncoderForwardBackward)->Arg(1)->Arg(2)->Unit(benchmark::kMillisecond)->UseRealTime();

}  // namespace
}  // namespace c2g2

BENCHMARK_MAIN();

// Noise-predictor cost per sampler step, libtorch module against
// FastNoisePredictor, for 1 and 2 threads: a plain ε call (batch 1, 34 rows)
// and the guided step the samplers make (batch 1 doubled to 2, through
// GuidedDenoiser), plus whole DDIM-50 and DDPM-500 windows. The weights are
// random: the cost does not depend on their values.
#include <benchmark/benchmark.h>

#include <memory>
#include <torch/torch.h>

#include <algorithm>
#include <optional>
#include <string>
#include <vector>

#include "model/latent_diffusion.h"
#include "model/noise_source.h"
#include "sampler/ddim_sampler.h"
#include "sampler/ddpm_sampler.h"
#include "sampler/fast_noise_predictor.h"
#include "sampler/guided_denoiser.h"
#include "sampler/kernels/kernel_set.h"

namespace c2g2 {
namespace {

constexpr double kGuidance = 1.15;

enum Engine { kLibtorch = 0, kFast = 1 };

struct Setup {
  model::LatentDiffusion ldm{model::ModelDims::ted_expressive()};
  torch::Tensor x_t = torch::randn({1, 34, 128});
  torch::Tensor beta = torch::full({1}, 0.01f);
  torch::Tensor context = torch::randn({1, 34, 160});
};

Setup& setup() {
  static Setup s;
  return s;
}

// "fast (avx512), guided step ..., 2 threads", and the thread count as a counter.
void label(benchmark::State& state, const std::string& what, int64_t engine, int threads) {
  const std::string name =
      engine == kFast ? std::string("fast (") + sampler::kernels::select_kernels(true).name + ")" : "libtorch";
  state.SetLabel(name + ", " + what + ", " + std::to_string(threads) + " thread" + (threads > 1 ? "s" : ""));
  state.counters["threads"] = threads;
}

// The fused predictor for `engine`, or null for the libtorch module.
std::unique_ptr<sampler::FastNoisePredictor> fused_predictor(int64_t engine, int threads,
                                                             const model::NoisePredictorImpl& net) {
  if (engine != kFast) return nullptr;
  sampler::FastNoisePredictorOptions o;
  o.threads = threads;
  return std::make_unique<sampler::FastNoisePredictor>(net, o);
}

// Plain ε, batch 1. Args: engine, threads.
void BM_Eps(benchmark::State& state) {
  torch::NoGradGuard no_grad;
  const int64_t engine = state.range(0);
  const int threads = static_cast<int>(state.range(1));
  at::set_num_threads(threads);
  Setup& s = setup();
  model::NoisePredictorImpl& net = *s.ldm->diffusion_net->net;
  if (engine == kFast) {
    const auto fast = fused_predictor(engine, threads, net);
    fast->prepare(s.context.data_ptr<float>(), 1);
    torch::Tensor out = torch::empty_like(s.x_t);
    for (auto _ : state) {
      fast->eps(s.x_t.data_ptr<float>(), s.beta.data_ptr<float>(), out.data_ptr<float>());
      benchmark::DoNotOptimize(out.data_ptr<float>());
    }
    label(state, "eps batch 1", engine, threads);
  } else {
    for (auto _ : state) benchmark::DoNotOptimize(net.forward(s.x_t, s.beta, s.context));
    label(state, "eps batch 1", engine, threads);
  }
}

// One guided step through GuidedDenoiser (network batch 2). Args: engine, threads.
void BM_GuidedStep(benchmark::State& state) {
  torch::NoGradGuard no_grad;
  const int64_t engine = state.range(0);
  const int threads = static_cast<int>(state.range(1));
  at::set_num_threads(threads);
  Setup& s = setup();
  const auto fast = fused_predictor(engine, threads, *s.ldm->diffusion_net->net);
  sampler::GuidedDenoiser denoiser(s.ldm, s.context, kGuidance, fast.get());
  const torch::Tensor& betas = s.ldm->diffusion_net->var_sched->betas;
  for (auto _ : state) benchmark::DoNotOptimize(denoiser(s.x_t, 250, betas));
  label(state, "guided step batch 1 (2 samples)", engine, threads);
}

// A whole window: DDIM over 50 steps (args engine, threads) or DDPM over the
// 500-step schedule (third arg 500). The real-time factor is 34/15 s over the
// window's time.
void BM_Window(benchmark::State& state) {
  torch::NoGradGuard no_grad;
  const int64_t engine = state.range(0);
  const int threads = static_cast<int>(state.range(1));
  const int64_t ddpm_steps = state.range(2);
  at::set_num_threads(threads);
  Setup& s = setup();
  const auto fast = fused_predictor(engine, threads, *s.ldm->diffusion_net->net);
  sampler::GuidedDenoiser denoiser(s.ldm, s.context, kGuidance, fast.get());
  const auto& schedule = *s.ldm->diffusion_net->var_sched;
  model::SeededNoise noise(7);
  for (auto _ : state) {
    torch::Tensor x0 = ddpm_steps ? sampler::sample_ddpm(denoiser, schedule, {1, 34, 128}, noise)
                                  : sampler::sample_ddim(denoiser, schedule, {1, 34, 128}, 50, 0.0, noise);
    benchmark::DoNotOptimize(x0.data_ptr<float>());
  }
  const int64_t steps = ddpm_steps ? ddpm_steps : 50;
  label(state, (ddpm_steps ? "DDPM-" : "DDIM-") + std::to_string(steps) + " window", engine, threads);
  state.counters["per_step"] = benchmark::Counter(static_cast<double>(steps), benchmark::Counter::kIsIterationInvariantRate |
                                                                                 benchmark::Counter::kInvert);
}

// The machine is shared: report the best repetition next to the mean.
double fastest(const std::vector<double>& v) { return *std::min_element(v.begin(), v.end()); }

BENCHMARK(BM_Eps)->ArgNames({"fast", "threads"})->ArgsProduct({{kLibtorch, kFast}, {1, 2}})
    ->Unit(benchmark::kMillisecond)->UseRealTime()->Repetitions(5)->ComputeStatistics("min", fastest);
BENCHMARK(BM_GuidedStep)->ArgNames({"fast", "threads"})->ArgsProduct({{kLibtorch, kFast}, {1, 2}})
    ->Unit(benchmark::kMillisecond)->UseRealTime()->Repetitions(5)->ComputeStatistics("min", fastest);
BENCHMARK(BM_Window)->ArgNames({"fast", "threads", "ddpm"})->ArgsProduct({{kLibtorch, kFast}, {1, 2}, {0}})
    ->Unit(benchmark::kMillisecond)->UseRealTime()->Repetitions(3)->ComputeStatistics("min", fastest);
BENCHMARK(BM_Window)->ArgNames({"fast", "threads", "ddpm"})->ArgsProduct({{kLibtorch, kFast}, {1, 2}, {500}})
    ->Unit(benchmark::kMillisecond)->UseRealTime()->Iterations(1)->Repetitions(3)->ComputeStatistics("min", fastest);

}  // namespace
}  // namespace c2g2

BENCHMARK_MAIN();

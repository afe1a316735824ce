// Noise-predictor cost per sampler step, libtorch module against
// FastNoisePredictor (each kernel set this CPU runs: the `isa` argument caps
// it; its GEMMs in the hand kernels, in oneDNN float32 or in oneDNN bfloat16:
// the `engine` argument), for 1 and 2 threads: a plain ε call (batch 1, 34 rows) and the guided
// step the samplers make (batch 1 doubled to 2, through GuidedDenoiser), plus
// whole DDIM-50 and DDPM-500 windows. The weights are random: the cost does
// not depend on their values.
#include <benchmark/benchmark.h>
#include <immintrin.h>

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
#include "sampler/kernels/onednn_gemm.h"

namespace c2g2 {
namespace {

constexpr double kGuidance = 1.15;

// kFast: the hand kernels' GEMMs; kOnednn, kBf16: oneDNN's, fp32 or bf16.
enum Engine { kLibtorch = 0, kFast = 1, kOnednn = 2, kBf16 = 3 };
using sampler::kernels::Isa;
using sampler::kernels::Precision;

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

// The kernel-set cap of a row (its `isa` argument: 0 portable, 1 AVX2, 2
// AVX-512); false, with the row skipped, where this CPU has no set of that
// instruction set (a lower one would stand in under the wrong name).
bool kernel_cap(benchmark::State& state, int arg, Isa* cap) {
  *cap = static_cast<Isa>(state.range(arg));
  if (sampler::kernels::select_kernels(*cap).isa == *cap) return true;
  state.SkipWithError("no kernel set of this instruction set on this CPU");
  return false;
}

// "fast (avx512, onednn bf16), guided step ..., 2 threads", and the thread count as a counter.
void label(benchmark::State& state, const std::string& what, int64_t engine, int threads, Isa cap,
           const sampler::FastNoisePredictor* fast) {
  std::string name = "libtorch";
  if (fast)
    name = std::string("fast (") + fast->kernel_name() + ", " + (fast->uses_onednn() ? "onednn " : "hand ") +
           (fast->precision() == Precision::kBf16 ? "bf16" : "fp32") + ")";
  state.SetLabel(name + ", " + what + ", " + std::to_string(threads) + " thread" + (threads > 1 ? "s" : ""));
  state.counters["threads"] = threads;
}

// The fused predictor for `engine`, or null for the libtorch module.
std::unique_ptr<sampler::FastNoisePredictor> fused_predictor(int64_t engine, int threads, Isa cap,
                                                             const model::NoisePredictorImpl& net) {
  if (engine == kLibtorch) return nullptr;
  sampler::FastNoisePredictorOptions o;
  o.threads = threads;
  o.isa = cap;
  o.onednn = engine == kOnednn;
  o.precision = engine == kBf16 ? Precision::kBf16 : Precision::kFp32;
  return std::make_unique<sampler::FastNoisePredictor>(net, o);
}

// False, with the row skipped, where oneDNN does not run the row's engine here
// (it would fall back under the wrong name).
bool engine_runs(benchmark::State& state, int64_t engine, Isa cap) {
  if (engine == kLibtorch || engine == kFast) return true;
  if (sampler::kernels::onednn_runs(cap, engine == kBf16 ? Precision::kBf16 : Precision::kFp32)) return true;
  state.SkipWithError("oneDNN does not run this precision under this cap here");
  return false;
}

// Plain ε, batch 1. Args: engine, threads, isa.
void BM_Eps(benchmark::State& state) {
  torch::NoGradGuard no_grad;
  const int64_t engine = state.range(0);
  const int threads = static_cast<int>(state.range(1));
  Isa cap;
  if (!kernel_cap(state, 2, &cap) || !engine_runs(state, engine, cap)) return;
  at::set_num_threads(threads);
  Setup& s = setup();
  model::NoisePredictorImpl& net = *s.ldm->diffusion_net->net;
  if (engine != kLibtorch) {
    const auto fast = fused_predictor(engine, threads, cap, net);
    fast->prepare(s.context.data_ptr<float>(), 1);
    torch::Tensor out = torch::empty_like(s.x_t);
    for (auto _ : state) {
      fast->eps(s.x_t.data_ptr<float>(), s.beta.data_ptr<float>(), out.data_ptr<float>());
      benchmark::DoNotOptimize(out.data_ptr<float>());
    }
    label(state, "eps batch 1", engine, threads, cap, fast.get());
  } else {
    for (auto _ : state) benchmark::DoNotOptimize(net.forward(s.x_t, s.beta, s.context));
    label(state, "eps batch 1", engine, threads, cap, nullptr);
  }
}

// One guided step through GuidedDenoiser (network batch 2). Args: engine, threads, isa.
void BM_GuidedStep(benchmark::State& state) {
  torch::NoGradGuard no_grad;
  const int64_t engine = state.range(0);
  const int threads = static_cast<int>(state.range(1));
  Isa cap;
  if (!kernel_cap(state, 2, &cap) || !engine_runs(state, engine, cap)) return;
  at::set_num_threads(threads);
  Setup& s = setup();
  const auto fast = fused_predictor(engine, threads, cap, *s.ldm->diffusion_net->net);
  sampler::GuidedDenoiser denoiser(s.ldm, s.context, kGuidance, fast.get());
  const torch::Tensor& betas = s.ldm->diffusion_net->var_sched->betas;
  for (auto _ : state) benchmark::DoNotOptimize(denoiser(s.x_t, 250, betas));
  label(state, "guided step batch 1 (2 samples)", engine, threads, cap, fast.get());
  // The step's arithmetic (GEMMs and attention, both samples) over its time.
  if (fast)
    state.counters["GFLOP/s"] = benchmark::Counter(fast->flops(2) * static_cast<double>(state.iterations()),
                                                   benchmark::Counter::kIsRate, benchmark::Counter::kIs1000);
}

// One guided step for `windows` windows at once (network batch 2·windows), as
// a caller with several windows ready at the same step would run it, against
// the same windows one at a time. Args: engine, threads, windows, batched.
// The per_window counter is the time of one window's step.
void BM_GuidedStepWindows(benchmark::State& state) {
  torch::NoGradGuard no_grad;
  const int64_t engine = state.range(0);
  const int threads = static_cast<int>(state.range(1));
  const int64_t windows = state.range(2);
  const bool batched = state.range(3) != 0;
  if (!engine_runs(state, engine, Isa::kAvx512)) return;
  at::set_num_threads(threads);
  Setup& s = setup();
  const auto fast = fused_predictor(engine, threads, Isa::kAvx512, *s.ldm->diffusion_net->net);
  const torch::Tensor& betas = s.ldm->diffusion_net->var_sched->betas;
  const torch::Tensor context = torch::randn({windows, 34, 160}), x_t = torch::randn({windows, 34, 128});
  if (batched) {  // one predictor for all
    sampler::GuidedDenoiser denoiser(s.ldm, context, kGuidance, fast.get());
    for (auto _ : state) benchmark::DoNotOptimize(denoiser(x_t, 250, betas));
  } else {  // each window its own predictor, as each stream has
    std::vector<std::unique_ptr<sampler::FastNoisePredictor>> predictors;
    std::vector<sampler::GuidedDenoiser> denoisers;
    for (int64_t w = 0; w < windows; ++w) {
      predictors.push_back(fused_predictor(engine, threads, Isa::kAvx512, *s.ldm->diffusion_net->net));
      denoisers.emplace_back(s.ldm, context.slice(0, w, w + 1), kGuidance, predictors.back().get());
    }
    for (auto _ : state)
      for (int64_t w = 0; w < windows; ++w) benchmark::DoNotOptimize(denoisers[w](x_t.slice(0, w, w + 1), 250, betas));
  }
  label(state, std::to_string(windows) + " windows' guided step, " + (batched ? "batched" : "one by one"), engine,
        threads, Isa::kAvx512, fast.get());
  state.counters["per_window"] = benchmark::Counter(static_cast<double>(windows),
                                                    benchmark::Counter::kIsIterationInvariantRate |
                                                        benchmark::Counter::kInvert);
}

// A whole window: DDIM over 50 steps (args engine, threads, isa) or DDPM over
// the 500-step schedule (fourth arg 500). The real-time factor is 34/15 s over
// the window's time.
void BM_Window(benchmark::State& state) {
  torch::NoGradGuard no_grad;
  const int64_t engine = state.range(0);
  const int threads = static_cast<int>(state.range(1));
  Isa cap;
  if (!kernel_cap(state, 2, &cap) || !engine_runs(state, engine, cap)) return;
  const int64_t ddpm_steps = state.range(3);
  at::set_num_threads(threads);
  Setup& s = setup();
  const auto fast = fused_predictor(engine, threads, cap, *s.ldm->diffusion_net->net);
  sampler::GuidedDenoiser denoiser(s.ldm, s.context, kGuidance, fast.get());
  const auto& schedule = *s.ldm->diffusion_net->var_sched;
  model::SeededNoise noise(7);
  for (auto _ : state) {
    torch::Tensor x0 = ddpm_steps ? sampler::sample_ddpm(denoiser, schedule, {1, 34, 128}, noise)
                                  : sampler::sample_ddim(denoiser, schedule, {1, 34, 128}, 50, 0.0, noise);
    benchmark::DoNotOptimize(x0.data_ptr<float>());
  }
  const int64_t steps = ddpm_steps ? ddpm_steps : 50;
  label(state, (ddpm_steps ? "DDPM-" : "DDIM-") + std::to_string(steps) + " window", engine, threads, cap,
        fast.get());
  state.counters["per_step"] = benchmark::Counter(static_cast<double>(steps), benchmark::Counter::kIsIterationInvariantRate |
                                                                                 benchmark::Counter::kInvert);
}

// The core's arithmetic limits, for the GFLOP/s above: independent chains of
// FMAs (enough to cover the latency on two pipes), one thread, in AVX-512
// and in AVX2 registers (an AVX2 machine's limit at this core's clock), and
// of AVX-512 bf16 dot products (vdpbf16ps: two products a lane).
constexpr int kChains = 16;

__attribute__((target("avx512f,fma"), noinline)) float fma_chains_avx512(int64_t rounds) {
  __m512 acc[kChains];
  for (int i = 0; i < kChains; ++i) acc[i] = _mm512_set1_ps(0.001f * static_cast<float>(i));
  const __m512 scale = _mm512_set1_ps(0.999f), add = _mm512_set1_ps(0.0001f);
  for (int64_t r = 0; r < rounds; ++r)
    for (int i = 0; i < kChains; ++i) acc[i] = _mm512_fmadd_ps(acc[i], scale, add);
  __m512 sum = acc[0];
  for (int i = 1; i < kChains; ++i) sum = _mm512_add_ps(sum, acc[i]);
  return _mm512_reduce_add_ps(sum);
}

// AVX2 has 16 ymm registers: 12 chains and the two constants fit.
constexpr int kChainsAvx2 = 12;

__attribute__((target("avx2,fma"), noinline)) float fma_chains_avx2(int64_t rounds) {
  __m256 acc[kChainsAvx2];
  for (int i = 0; i < kChainsAvx2; ++i) acc[i] = _mm256_set1_ps(0.001f * static_cast<float>(i));
  const __m256 scale = _mm256_set1_ps(0.999f), add = _mm256_set1_ps(0.0001f);
  for (int64_t r = 0; r < rounds; ++r)
    for (int i = 0; i < kChainsAvx2; ++i) acc[i] = _mm256_fmadd_ps(acc[i], scale, add);
  __m256 sum = acc[0];
  for (int i = 1; i < kChainsAvx2; ++i) sum = _mm256_add_ps(sum, acc[i]);
  alignas(32) float lanes[8];
  _mm256_store_ps(lanes, sum);
  return lanes[0];
}

__attribute__((target("avx512f,avx512bf16"), noinline)) float dpbf16_chains(int64_t rounds) {
  __m512 acc[kChains];
  for (int i = 0; i < kChains; ++i) acc[i] = _mm512_set1_ps(0.001f * static_cast<float>(i));
  const __m512bh x = _mm512_cvtne2ps_pbh(_mm512_set1_ps(0.5f), _mm512_set1_ps(0.25f));
  for (int64_t r = 0; r < rounds; ++r)
    for (int i = 0; i < kChains; ++i) acc[i] = _mm512_dpbf16_ps(acc[i], x, x);
  __m512 sum = acc[0];
  for (int i = 1; i < kChains; ++i) sum = _mm512_add_ps(sum, acc[i]);
  return _mm512_reduce_add_ps(sum);
}

// Args: 1 AVX2 FMA, 2 AVX-512 FMA, 3 AVX-512 bf16 dot products.
void BM_Peak(benchmark::State& state) {
  const int64_t kind = state.range(0);
  const bool runs = kind == 1   ? __builtin_cpu_supports("avx2") && __builtin_cpu_supports("fma")
                    : kind == 2 ? __builtin_cpu_supports("avx512f")
                                : __builtin_cpu_supports("avx512f") && __builtin_cpu_supports("avx512bf16");
  if (!runs) {
    state.SkipWithError("this CPU lacks the instructions");
    return;
  }
  constexpr int64_t kRounds = 1 << 16;
  for (auto _ : state) {
    int64_t rounds = kRounds;
    benchmark::DoNotOptimize(rounds);  // not hoisted out of the loop
    benchmark::DoNotOptimize(kind == 1 ? fma_chains_avx2(rounds) : kind == 2 ? fma_chains_avx512(rounds)
                                                                             : dpbf16_chains(rounds));
  }
  // FLOPs an instruction does: 2 per lane (multiply, add), twice that for a bf16 pair.
  const double per_instruction = kind == 1 ? 2.0 * 8 : kind == 2 ? 2.0 * 16 : 4.0 * 16;
  const int chains = kind == 1 ? kChainsAvx2 : kChains;
  const double flops = per_instruction * chains * kRounds * static_cast<double>(state.iterations());
  state.counters["GFLOP/s"] = benchmark::Counter(flops, benchmark::Counter::kIsRate, benchmark::Counter::kIs1000);
  state.SetLabel(kind == 1 ? "fp32 FMA, AVX2" : kind == 2 ? "fp32 FMA, AVX-512" : "bf16 dot products, AVX-512 bf16");
}

// The machine is shared: report the best repetition next to the mean.
double fastest(const std::vector<double>& v) { return *std::min_element(v.begin(), v.end()); }

// The libtorch rows (isa 2, unused), then the fused ones for every cap in
// `isas` (the hand kernels, oneDNN fp32 and oneDNN bf16; the portable set has
// only the first); `extra` is appended to each row's arguments.
void engine_rows(benchmark::internal::Benchmark* b, std::vector<Isa> isas, std::vector<int64_t> extra) {
  auto row = [&](int64_t engine, int64_t threads, Isa isa) {
    std::vector<int64_t> args{engine, threads, static_cast<int64_t>(isa)};
    args.insert(args.end(), extra.begin(), extra.end());
    b->Args(args);
  };
  for (int64_t threads : {1, 2}) row(kLibtorch, threads, Isa::kAvx512);
  for (Isa isa : isas)
    for (int64_t engine : {kFast, kOnednn, kBf16})
      if (engine == kFast || isa != Isa::kPortable)
        for (int64_t threads : {1, 2}) row(engine, threads, isa);
}
void every_set(benchmark::internal::Benchmark* b) {
  engine_rows(b, {Isa::kPortable, Isa::kAvx2, Isa::kAvx512}, {});
}
void every_set_ddim(benchmark::internal::Benchmark* b) {
  engine_rows(b, {Isa::kPortable, Isa::kAvx2, Isa::kAvx512}, {0});
}
// DDPM-500 windows with the portable kernels would take minutes.
void vector_sets_ddpm(benchmark::internal::Benchmark* b) { engine_rows(b, {Isa::kAvx2, Isa::kAvx512}, {500}); }

BENCHMARK(BM_Peak)->ArgName("kind")->DenseRange(1, 3)->Repetitions(5)->ComputeStatistics("min", fastest);
BENCHMARK(BM_Eps)->ArgNames({"engine", "threads", "isa"})->Apply(every_set)
    ->Unit(benchmark::kMillisecond)->UseRealTime()->Repetitions(5)->ComputeStatistics("min", fastest);
BENCHMARK(BM_GuidedStep)->ArgNames({"engine", "threads", "isa"})->Apply(every_set)
    ->Unit(benchmark::kMillisecond)->UseRealTime()->Repetitions(5)->ComputeStatistics("min", fastest);
BENCHMARK(BM_GuidedStepWindows)->ArgNames({"engine", "threads", "windows", "batched"})
    ->ArgsProduct({{kFast, kBf16}, {1, 2}, {2, 4}, {0, 1}})
    ->Unit(benchmark::kMillisecond)->UseRealTime()->Repetitions(5)->ComputeStatistics("min", fastest);
BENCHMARK(BM_Window)->ArgNames({"engine", "threads", "isa", "ddpm"})->Apply(every_set_ddim)
    ->Unit(benchmark::kMillisecond)->UseRealTime()->Repetitions(3)->ComputeStatistics("min", fastest);
BENCHMARK(BM_Window)->ArgNames({"engine", "threads", "isa", "ddpm"})->Apply(vector_sets_ddpm)
    ->Unit(benchmark::kMillisecond)->UseRealTime()->Iterations(1)->Repetitions(3)->ComputeStatistics("min", fastest);

}  // namespace
}  // namespace c2g2

BENCHMARK_MAIN();
